# lit configuration for slc. Tests are .sl (shaders), .slir (IR) and .test files
# under this directory; RUN lines use the substitutions below.
import os
import lit.formats

config.name = "slc"
config.test_format = lit.formats.ShTest(execute_external=True)
config.suffixes = [".sl", ".slir", ".test", ".c"]
config.excludes = ["Inputs", "CMakeLists.txt", "lit.cfg.py", "lit.site.cfg.py", "lit.site.cfg.py.in"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = os.path.join(config.slc_obj_root, "testsuite", "lit")

# Tools: our own binaries first, then FileCheck, not and count from LLVM 19.
config.environment["PATH"] = os.pathsep.join(
    [config.slc_tools_dir, config.llvm_tools_dir, config.environment.get("PATH", os.environ["PATH"])])
config.substitutions.append(("%slc-opt", os.path.join(config.slc_tools_dir, "slc-opt")))
config.substitutions.append(("%slc", os.path.join(config.slc_tools_dir, "slc")))
config.substitutions.append(("%examples", os.path.join(config.slc_src_root, "examples")))
# The Companion's original shaders, when the build found them (testsuite/CMakeLists.txt).
if getattr(config, "companion_dir", ""):
    config.available_features.add("companion")
    config.substitutions.append(("%companion", config.companion_dir))
# %cc compiles emitted C against the runtime exactly as the product does.
config.substitutions.append(
    ("%cc", "%s -std=c99 -Wall -Wextra -Werror -O2 -I%s" % (config.clang, config.runtime_include)))
config.substitutions.append(("%slrt", os.path.join(config.runtime_lib_dir, "libslrt.a")))

# Deterministic diagnostics: no colours.
config.environment["TERM"] = "dumb"
