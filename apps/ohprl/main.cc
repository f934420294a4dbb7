// ohprl: see `ohprl help`.
#include <string>
#include <vector>

#include "apps/ohprl/commands.h"

int main(int argc, char** argv) {
  return ohprl::cli::run_main(std::vector<std::string>(argv + 1, argv + argc));
}
