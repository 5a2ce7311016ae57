// recto-cli: the headless, scriptable face of Recto. All logic lives in recto::cli.
#include "recto/cli/cli.h"

int main(int argc, char** argv) { return recto::cli::run(argc, argv); }
