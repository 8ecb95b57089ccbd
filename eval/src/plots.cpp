#include "rvio/eval/plots.h"

#include <unistd.h>

namespace rvio::eval {

std::string systemPython() {
  const char* debian = "/usr/bin/python3";
  return access(debian, X_OK) == 0 ? debian : "python3";
}

bool pythonHasModule(const std::string& python, const std::string& module) {
  try {
    return process::runProcess({python, "-c", "import " + module}).exit_code == 0;
  } catch (const std::exception&) {
    return false;
  }
}

process::ProcessResult runPlotScript(const std::string& script,
                            const std::string& run_dir,
                            const std::string& python) {
  return process::runProcess({python, script, run_dir});
}

}  // namespace rvio::eval
