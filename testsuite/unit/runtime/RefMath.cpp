// RefMath.cpp -- random ranges and exact comparisons for the runtime tests.
#include "RefMath.h"

#include <cmath>
#include <cstdlib>

namespace slrt_test {

double opaque(double V) { return V; }

int caseCount(int Default) {
  const char *Full = std::getenv("SLC_FULL_TESTS");
  return (Full && std::string(Full) == "1") ? 1000000 : Default;
}

double RangeGen::uniform(double A, double B) {
  return std::uniform_real_distribution<double>(A, B)(Rng);
}

bool RangeGen::coin(double P) { return uniform(0.0, 1.0) < P; }

void RangeGen::range(const std::vector<double> &Specials, double &Lo, double &Hi) {
  double Sign = coin(0.5) ? 1.0 : -1.0, C;
  int Kind = static_cast<int>(Rng() % 10);
  if (Kind < 4 && !Specials.empty())
    C = Specials[Rng() % Specials.size()];
  else if (Kind < 6)
    C = Sign * std::pow(10.0, uniform(-3.0, 3.0));
  else if (Kind == 7)
    C = Sign * std::pow(10.0, uniform(3.0, 12.0));
  else if (Kind == 8)
    C = uniform(-1.0, 1.0);
  else
    C = Sign * uniform(0.0, 10.0);
  double W;
  switch (Rng() % 9) {
  case 0:
    W = 1e-12 * std::fmax(1.0, std::fabs(C));
    break;
  case 1:
  case 2:
    W = std::pow(10.0, uniform(-9.0, -3.0));
    break;
  case 3:
  case 4:
  case 5:
    W = std::pow(10.0, uniform(-3.0, 0.5));
    break;
  case 6:
  case 7:
    W = std::pow(10.0, uniform(0.5, 2.0));
    break;
  default:
    W = std::pow(10.0, uniform(2.0, 12.0));
    break;
  }
  double F = coin(0.2) ? (coin(0.5) ? 0.0 : 1.0) : uniform(0.0, 1.0);
  Lo = C - W * F;
  Hi = C + W * (1.0 - F);
  if (Lo > Hi)
    std::swap(Lo, Hi);
}

bool inside(const Big &V, double Lo, double Hi) {
  if (mpfr_nan_p(V.get()))
    return false;
  return mpfr_cmp_d(V.get(), Lo) >= 0 && mpfr_cmp_d(V.get(), Hi) <= 0;
}

} // namespace slrt_test
