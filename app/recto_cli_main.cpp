// recto-cli: the headless, scriptable face of Recto. All logic lives in recto::cli.
#include "recto/cli/cli.h"
#include "recto/core/memory_tuning.h"

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();
  return recto::cli::run(argc, argv);
}
