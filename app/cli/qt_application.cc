#include "app/cli/qt_application.h"

namespace acrl::cli {

int& qtArgc() {
  static int argc = 1;
  return argc;
}

char** qtArgv() {
  static char name[] = "acrl-cli";
  static char* argv[] = {name, nullptr};
  return argv;
}

}  // namespace acrl::cli
