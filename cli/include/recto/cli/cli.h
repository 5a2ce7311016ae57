#pragma once
/// recto-cli: the contract that tests, benchmarks and batch users rely on. Exit status 0 on
/// success, 2 on bad input (one clear line on stderr), 1 on internal failure; `--json`
/// prints a machine-readable result; `--help` works on every command.

namespace recto::cli {

/// Runs the command line and returns the process exit status.
int run(int argc, char** argv);

}  // namespace recto::cli
