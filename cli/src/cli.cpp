#include "recto/cli/cli.h"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>

#include "command.h"
#include "recto/core/log.h"
#include "recto/core/version.h"
#include "recto/db/sqlite.h"

namespace recto::cli {
namespace {

std::vector<Command> allCommands() {
  std::vector<Command> all;
  for (auto group : {bookCommands, folioCommands, importCommands, fsckCommands, eventsCommands, qualityCommands, textureCommands, reconstructCommands}) {
    auto commands = group();
    all.insert(all.end(), commands.begin(), commands.end());
  }
#ifdef RECTO_CLI_HAS_PARAM
  for (auto& c : paramCommands()) all.push_back(std::move(c));
#endif
#ifdef RECTO_CLI_HAS_SYNTH
  for (auto& c : synthCommands()) all.push_back(std::move(c));
#endif
#ifdef RECTO_CLI_HAS_RESTORE
  for (auto& c : restoreCommands()) all.push_back(std::move(c));
#endif
  return all;
}

std::string usage(const Command& c) {
  std::ostringstream out;
  out << "usage: recto-cli " << c.name << " " << c.synopsis << "\n\n" << c.summary << "\n";
  if (!c.options.empty()) out << "\noptions:\n";
  for (const OptionSpec& o : c.options) {
    std::string left = "--" + o.name;
    std::string help = o.help;
    if (o.takesValue) {
      std::string metavar = "VALUE";
      if (auto colon = help.find(": "); colon != std::string::npos && colon < 20) {
        metavar = help.substr(0, colon);
        help = help.substr(colon + 2);
      }
      left += " " + metavar;
    }
    out << "  " << left << std::string(left.size() < 26 ? 26 - left.size() : 1, ' ') << help << "\n";
  }
  out << "  --json" << std::string(20, ' ') << "print a machine-readable result\n";
  out << "  --help" << std::string(20, ' ') << "show this help\n";
  return out.str();
}

std::string overview(const std::vector<Command>& commands) {
  std::ostringstream out;
  out << "recto-cli " << versionString()
      << ": digitise and restore damaged parchment books from the command line.\n\n"
         "usage: recto-cli COMMAND [options]   (recto-cli COMMAND --help for details)\n\ncommands:\n";
  for (const Command& c : commands) {
    out << "  " << c.name << std::string(c.name.size() < 16 ? 16 - c.name.size() : 1, ' ') << c.summary << "\n";
  }
  out << "\nExit status: 0 success, 2 bad input or a problem found in the data, 1 internal failure.\n";
  return out.str();
}

}  // namespace

int run(int argc, char** argv) {
  // Commands print their own one-line errors; library logging only on request.
  const char* level = std::getenv("RECTO_LOG");
  log::setThreshold(level == nullptr ? log::Level::Error
                    : std::string(level) == "debug" ? log::Level::Debug
                    : std::string(level) == "info"  ? log::Level::Info
                                                    : log::Level::Warning);
  const std::vector<std::string> tokens(argv + 1, argv + argc);
  const std::vector<Command> commands = allCommands();
  if (tokens.empty() || tokens[0] == "--help" || tokens[0] == "-h" || tokens[0] == "help") {
    std::cout << overview(commands);
    return tokens.empty() ? kExitBadInput : kExitOk;
  }
  if (tokens[0] == "--version" || tokens[0] == "version") {
    std::cout << agentString() << "\n";
    return kExitOk;
  }
  // Longest match: "book create" before "book".
  const Command* chosen = nullptr;
  std::size_t words = 0;
  for (const Command& c : commands) {
    std::istringstream parts(c.name);
    std::vector<std::string> nameWords;
    for (std::string w; parts >> w;) nameWords.push_back(w);
    if (nameWords.size() > tokens.size() || nameWords.size() <= words) continue;
    if (std::equal(nameWords.begin(), nameWords.end(), tokens.begin())) {
      chosen = &c;
      words = nameWords.size();
    }
  }
  if (chosen == nullptr) {
    // A known group without a valid subcommand gets the list of its subcommands.
    std::ostringstream known;
    for (const Command& c : commands) {
      if (c.name.rfind(tokens[0] + " ", 0) == 0) known << (known.tellp() > 0 ? ", " : "") << c.name;
    }
    if (known.tellp() > 0) {
      return fail({ErrorCode::BadInput, "\"" + tokens[0] + "\" needs a subcommand: " + known.str()});
    }
    return fail({ErrorCode::BadInput, "unknown command \"" + tokens[0] + "\" (see recto-cli --help)"});
  }
  auto args = Args::parse({tokens.begin() + long(words), tokens.end()}, chosen->options);
  if (!args) return fail({ErrorCode::BadInput, args.error().message + " (see recto-cli " + chosen->name + " --help)"});
  if (args->flag("help")) {
    std::cout << usage(*chosen);
    return kExitOk;
  }
  try {
    return chosen->run(*args);
  } catch (const db::DbError& e) {
    return fail({ErrorCode::Internal, e.what()});
  } catch (const std::exception& e) {
    return fail({ErrorCode::Internal, std::string("internal error: ") + e.what()});
  }
}

}  // namespace recto::cli
