//===- Parser.cpp - Reading the textual slc IR -----------------------------===//
//
// Recursive descent over the tokens of ir/Lexer.h; the grammar rule is written
// above each parse function. Every error goes through SourceMgr with the position
// of the offending token, and the parser stops at the first one.
//
//===----------------------------------------------------------------------===//

#include "ir/Parser.h"

#include "ir/Lexer.h"

#include "llvm/ADT/StringMap.h"
#include "llvm/Support/MemoryBuffer.h"

#include <cctype>
#include <cstdlib>

namespace slc {
namespace ir {

namespace {

class Parser {
public:
  Parser(llvm::SourceMgr &SM, unsigned BufferID, OpLocMap *Locs)
      : SM(SM), Lex(SM.getMemoryBuffer(BufferID)->getBuffer()), Locs(Locs) {
    Tok = Lex.next();
  }

  // module ::= func*
  std::unique_ptr<Module> parseModule() {
    auto M = std::make_unique<Module>();
    Mod = M.get();
    while (Tok.K != Token::Eof)
      if (!parseFunc())
        return nullptr;
    return M;
  }

private:
  //===-- token helpers --------------------------------------------------===//

  bool error(llvm::SMLoc L, const llvm::Twine &Msg) {
    SM.PrintMessage(L, llvm::SourceMgr::DK_Error, Msg);
    return false;
  }
  bool errorHere(const llvm::Twine &What) {
    if (Tok.K == Token::Error)
      return error(Tok.Loc, "invalid token '" + Tok.Text + "'");
    return error(Tok.Loc, "expected " + What + ", got " + describe(Tok));
  }
  void consume() { Tok = Lex.next(); }
  bool is(Token::Kind K) const { return Tok.K == K; }
  bool isWord(const char *W) const { return Tok.K == Token::Word && Tok.Text == W; }
  bool expect(Token::Kind K, const char *What) {
    if (!is(K))
      return errorHere(What);
    consume();
    return true;
  }
  bool expectWord(const char *W) {
    if (!isWord(W))
      return errorHere(std::string("'") + W + "'");
    consume();
    return true;
  }

  //===-- values ---------------------------------------------------------===//

  /// Binds %Name to \p V, resolving earlier forward uses.
  bool define(const Token &NameTok, Value *V) {
    const std::string &N = NameTok.Text;
    if (Defs.count(N))
      return error(NameTok.Loc, "redefinition of value %" + N);
    Defs[N] = V;
    bool AllDigits = true;
    for (char C : N)
      AllDigits &= std::isdigit(static_cast<unsigned char>(C)) != 0;
    if (!AllDigits)
      V->setName(N);
    auto It = Forward.find(N);
    if (It != Forward.end()) {
      replaceAllUsesWith(*CurFunc, It->second.Placeholder.get(), V);
      Forward.erase(It);
    }
    return true;
  }

  /// operand ::= '%' name
  bool parseOperand(Value *&V) {
    if (!is(Token::Percent))
      return errorHere("a value (%name)");
    auto It = Defs.find(Tok.Text);
    if (It != Defs.end()) {
      V = It->second;
    } else {
      auto &F = Forward[Tok.Text];
      if (!F.Placeholder) {
        F.Placeholder = std::make_unique<Value>(Value::Kind::Result, Type(), 0);
        F.FirstUse = Tok.Loc;
      }
      V = F.Placeholder.get();
    }
    consume();
    return true;
  }

  /// operand-list ::= (operand (',' operand)*)?
  /// Empty unless a '%' follows on the same line (so `yield` or `loopcap.hit` at the
  /// end of a line never takes the next line's result name).
  bool parseOperandList(std::vector<Value *> &Out) {
    if (!is(Token::Percent) || Tok.AtLineStart)
      return true;
    do {
      Value *V;
      if (!parseOperand(V))
        return false;
      Out.push_back(V);
    } while (is(Token::Comma) && (consume(), true));
    return true;
  }

  //===-- types and literals ------------------------------------------------===//

  /// type ::= ('uniform' | 'varying') kind ('[' integer ']')?
  bool parseType(Type &T) {
    if (!isWord("uniform") && !isWord("varying"))
      return errorHere("'uniform' or 'varying'");
    Detail D = isWord("varying") ? Detail::Varying : Detail::Uniform;
    consume();
    TypeKind K;
    if (!is(Token::Word) || !lookupKind(Tok.Text, K) || K == TypeKind::Void)
      return errorHere("a type (float, color, point, vector, normal, matrix, string, bool)");
    consume();
    unsigned Len = 0;
    if (is(Token::LBracket)) {
      consume();
      char *End = nullptr;
      long N = is(Token::Number) ? std::strtol(Tok.Text.c_str(), &End, 10) : 0;
      if (N <= 0 || *End != '\0')
        return errorHere("a positive array length");
      Len = static_cast<unsigned>(N);
      consume();
      if (!expect(Token::RBracket, "']'"))
        return false;
    }
    T = Type(K, D, Len);
    return true;
  }

  /// type-list ::= type (',' type)*
  bool parseTypeList(std::vector<Type> &Out) {
    do {
      Type T;
      if (!parseType(T))
        return false;
      Out.push_back(T);
    } while (is(Token::Comma) && (consume(), true));
    return true;
  }

  /// literal ::= number | 'true' | 'false' | 'inf' | 'nan' | string
  ///           | '(' literal-list ')' | '[' literal-list ']' | '{' literal-list '}'
  /// Nested numbers are flattened in order; the verifier checks the count.
  bool parseLiteral(Literal &L) {
    if (is(Token::Number) || isWord("inf") || isWord("nan")) {
      L.Numbers.push_back(std::strtod(Tok.Text.c_str(), nullptr));
    } else if (isWord("true") || isWord("false")) {
      L.Numbers.push_back(isWord("true") ? 1 : 0);
    } else if (is(Token::String)) {
      L.Str = Tok.Text;
    } else if (is(Token::LParen) || is(Token::LBracket) || is(Token::LBrace)) {
      Token::Kind Close = is(Token::LParen)     ? Token::RParen
                          : is(Token::LBracket) ? Token::RBracket
                                                : Token::RBrace;
      consume();
      if (!parseLiteral(L))
        return false;
      while (is(Token::Comma)) {
        consume();
        if (!parseLiteral(L))
          return false;
      }
      if (!is(Close))
        return errorHere("',' or the closing bracket of the literal");
    } else {
      return errorHere("a literal");
    }
    consume();
    return true;
  }

  /// loc ::= 'loc' '(' string ':' integer ':' integer ')'
  bool parseOptionalLoc(Op &O) {
    if (!isWord("loc"))
      return true;
    consume();
    Loc L;
    if (!expect(Token::LParen, "'('"))
      return false;
    if (!is(Token::String))
      return errorHere("a file name string");
    L.File = Tok.Text;
    consume();
    for (unsigned *Field : {&L.Line, &L.Col}) {
      if (!expect(Token::Colon, "':'"))
        return false;
      if (!is(Token::Number))
        return errorHere("a line or column number");
      *Field = static_cast<unsigned>(std::strtoul(Tok.Text.c_str(), nullptr, 10));
      consume();
    }
    O.setLoc(L);
    return expect(Token::RParen, "')'");
  }

  //===-- functions ------------------------------------------------------===//

  /// func ::= 'func' kind? '@' name '(' (param (',' param)*)? ')'
  ///          ('->' '(' type-list ')')? '{' region-body '}'
  bool parseFunc() {
    if (!expectWord("func"))
      return false;
    FuncKind Kind = FuncKind::Function;
    if (is(Token::Word) && !lookupFuncKind(Tok.Text, Kind))
      return errorHere("a shader kind (surface, displacement, light, volume, imager)");
    if (is(Token::Word))
      consume();
    if (!is(Token::At))
      return errorHere("a function name (@name)");
    if (Mod->lookup(Tok.Text))
      return error(Tok.Loc, "redefinition of function @" + Tok.Text);
    CurFunc = &Mod->addFunc(Tok.Text, Kind);
    Defs.clear();
    Forward.clear();
    consume();
    if (!parseParams())
      return false;
    if (is(Token::Arrow)) {
      consume();
      if (!expect(Token::LParen, "'('") || !parseTypeList(CurFunc->resultTypes()) ||
          !expect(Token::RParen, "')'"))
        return false;
    }
    if (!parseRegion(CurFunc->body()))
      return false;
    return checkForwardRefs();
  }

  bool checkForwardRefs() {
    for (auto &Entry : Forward)
      return error(Entry.second.FirstUse, "use of undefined value %" + Entry.first());
    return true;
  }

  bool parseParams() {
    if (!expect(Token::LParen, "'('"))
      return false;
    if (is(Token::RParen)) {
      consume();
      return true;
    }
    do {
      if (!parseParam())
        return false;
    } while (is(Token::Comma) && (consume(), true));
    return expect(Token::RParen, "',' or ')'");
  }

  /// param ::= '%' name ':' 'output'? type ('=' literal)?
  bool parseParam() {
    if (!is(Token::Percent))
      return errorHere("a parameter name (%name)");
    Token NameTok = Tok;
    consume();
    if (!expect(Token::Colon, "':'"))
      return false;
    bool IsOutput = isWord("output");
    if (IsOutput)
      consume();
    Type T;
    if (!parseType(T))
      return false;
    Value *V;
    if (is(Token::Equal)) {
      consume();
      Literal L;
      if (!parseLiteral(L))
        return false;
      V = CurFunc->addParam(NameTok.Text, T, L, IsOutput);
    } else {
      V = CurFunc->addParam(NameTok.Text, T, IsOutput);
    }
    return define(NameTok, V);
  }

  /// region ::= '{' op* '}'
  bool parseRegion(Region &R) {
    if (!expect(Token::LBrace, "'{'"))
      return false;
    while (!is(Token::RBrace)) {
      if (is(Token::Eof))
        return errorHere("'}'");
      if (!parseOp(R))
        return false;
    }
    consume();
    return true;
  }

  //===-- ops ------------------------------------------------------------===//

  /// op ::= (result-list '=')? mnemonic op-body (':' type-list)? loc? regions
  bool parseOp(Region &R) {
    llvm::SMLoc Start = Tok.Loc;
    std::vector<Token> ResultNames;
    if (is(Token::Percent)) {
      do {
        if (!is(Token::Percent))
          return errorHere("a result name (%name)");
        ResultNames.push_back(Tok);
        consume();
      } while (is(Token::Comma) && (consume(), true));
      if (!expect(Token::Equal, "'='"))
        return false;
    }
    OpCode Code;
    if (!is(Token::Word) || !lookupOpCode(Tok.Text, Code))
      return is(Token::Word) ? error(Tok.Loc, "unknown operation '" + Tok.Text + "'")
                             : errorHere("an operation name");
    llvm::SMLoc CodeLoc = Tok.Loc;
    consume();
    Op *O = R.insert(R.ops().end(), std::make_unique<Op>(Code));
    if (Locs)
      (*Locs)[O] = Start;
    std::vector<Token> IterNames;
    if (!parseOpBody(*O, IterNames))
      return false;
    std::vector<Type> Types;
    if (!ResultNames.empty() && !is(Token::Colon))
      return errorHere("':' and the result types");
    if (is(Token::Colon)) {
      consume();
      if (!parseTypeList(Types))
        return false;
    }
    if (!parseOptionalLoc(*O))
      return false;
    if (Types.size() != ResultNames.size())
      return error(CodeLoc, "'" + std::string(O->name()) + "' has " +
                                std::to_string(ResultNames.size()) + " result names but " +
                                std::to_string(Types.size()) + " result types");
    if (!IterNames.empty() && IterNames.size() != Types.size())
      return error(CodeLoc, "expected one result per iteration argument");
    for (unsigned I = 0; I < IterNames.size(); ++I)
      if (!define(IterNames[I], O->addIterArg(Types[I])))
        return false;
    if (!parseOpRegions(*O))
      return false;
    for (unsigned I = 0; I < Types.size(); ++I)
      if (!define(ResultNames[I], O->addResult(Types[I])))
        return false;
    return true;
  }

  /// The part between the mnemonic and the result types.
  bool parseOpBody(Op &O, std::vector<Token> &IterNames) {
    switch (O.code()) {
    case OpCode::Constant: {
      Literal L;
      if (!parseLiteral(L))
        return false;
      O.setLiteral(L);
      return true;
    }
    case OpCode::Global:
      return parseSymbolWord(O);
    case OpCode::StoreGlobal:
      return parseSymbolWord(O) && expect(Token::Comma, "','") && parseOperands(O);
    case OpCode::Call:
    case OpCode::CallFunc:
      return parseCallBody(O);
    case OpCode::Loop:
      return parseIterArgs(O, IterNames);
    case OpCode::Illuminance:
    case OpCode::Illuminate:
    case OpCode::Solar:
      return expect(Token::LParen, "'('") && parseOperands(O) &&
             expect(Token::RParen, "')'") && parseIterArgs(O, IterNames);
    default:
      return parseOperands(O);
    }
  }

  bool parseOperands(Op &O) {
    std::vector<Value *> Ops = O.operands();
    if (!parseOperandList(Ops))
      return false;
    O.setOperands(Ops);
    return true;
  }

  bool parseSymbolWord(Op &O) {
    if (!is(Token::Word))
      return errorHere("a global name");
    O.setSymbol(Tok.Text);
    consume();
    return true;
  }

  /// call-body ::= 'varying'? '@' name '(' operand-list ')'
  bool parseCallBody(Op &O) {
    if (isWord("varying")) {
      if (O.code() != OpCode::Call)
        return errorHere("'@'");
      O.setVaryingCall(true);
      consume();
    }
    if (!is(Token::At))
      return errorHere("a callee name (@name)");
    O.setSymbol(Tok.Text);
    consume();
    return expect(Token::LParen, "'('") && parseOperands(O) &&
           expect(Token::RParen, "',' or ')'");
  }

  /// iter-args ::= ('iter' '(' '%' name '=' operand (',' ...)* ')')?
  bool parseIterArgs(Op &O, std::vector<Token> &IterNames) {
    if (!isWord("iter"))
      return true;
    consume();
    if (!expect(Token::LParen, "'('"))
      return false;
    do {
      if (!is(Token::Percent))
        return errorHere("an iteration argument name (%name)");
      IterNames.push_back(Tok);
      consume();
      Value *Init;
      if (!expect(Token::Equal, "'='") || !parseOperand(Init))
        return false;
      O.addOperand(Init);
    } while (is(Token::Comma) && (consume(), true));
    return expect(Token::RParen, "',' or ')'");
  }

  /// if-regions ::= region 'else' region; loop-regions ::= region 'do' region;
  /// light-regions ::= region
  bool parseOpRegions(Op &O) {
    switch (O.info().Family) {
    case OpFamily::Branch:
      return parseRegion(O.region(0)) && expectWord("else") && parseRegion(O.region(1));
    case OpFamily::Loop:
      return parseRegion(O.region(0)) && expectWord("do") && parseRegion(O.region(1));
    case OpFamily::Light:
      return parseRegion(O.region(0));
    default:
      return true;
    }
  }

  struct ForwardRef {
    std::unique_ptr<Value> Placeholder;
    llvm::SMLoc FirstUse;
  };

  llvm::SourceMgr &SM;
  Lexer Lex;
  OpLocMap *Locs;
  Token Tok;
  Module *Mod = nullptr;
  Func *CurFunc = nullptr;
  llvm::StringMap<Value *> Defs;
  llvm::StringMap<ForwardRef> Forward;
};

} // namespace

std::unique_ptr<Module> parseModule(llvm::SourceMgr &SM, unsigned BufferID,
                                    OpLocMap *Locs) {
  return Parser(SM, BufferID, Locs).parseModule();
}

std::unique_ptr<Module> parseModuleText(llvm::StringRef Text, llvm::StringRef Name) {
  llvm::SourceMgr SM;
  unsigned ID = SM.AddNewSourceBuffer(llvm::MemoryBuffer::getMemBufferCopy(Text, Name),
                                      llvm::SMLoc());
  return parseModule(SM, ID);
}

} // namespace ir
} // namespace slc
