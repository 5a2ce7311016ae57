#include "args.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>

namespace recto::cli {

Result<Args> Args::parse(const std::vector<std::string>& tokens, const std::vector<OptionSpec>& options) {
  Args args;
  auto find = [&](const std::string& name) -> const OptionSpec* {
    static const OptionSpec json{"json", false, ""}, help{"help", false, ""};
    if (name == "json") return &json;
    if (name == "help") return &help;
    auto it = std::find_if(options.begin(), options.end(), [&](const OptionSpec& o) { return o.name == name; });
    return it == options.end() ? nullptr : &*it;
  };
  bool onlyPositionals = false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& token = tokens[i];
    if (onlyPositionals || token.size() < 3 || token.rfind("--", 0) != 0) {
      if (token == "--") {
        onlyPositionals = true;
        continue;
      }
      if (token == "-h") {
        args.flags_.insert("help");
        continue;
      }
      args.positionals_.push_back(token);
      continue;
    }
    std::string name = token.substr(2);
    std::optional<std::string> inlineValue;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name.resize(eq);
    }
    const OptionSpec* spec = find(name);
    if (spec == nullptr) return Error{ErrorCode::BadInput, "unknown option --" + name};
    if (!spec->takesValue) {
      if (inlineValue) return Error{ErrorCode::BadInput, "option --" + name + " takes no value"};
      args.flags_.insert(name);
      continue;
    }
    if (inlineValue) {
      args.values_[name] = *inlineValue;
    } else if (i + 1 < tokens.size()) {
      args.values_[name] = tokens[++i];
    } else {
      return Error{ErrorCode::BadInput, "option --" + name + " needs a value"};
    }
  }
  return args;
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

Result<std::string> Args::required(const std::string& name) const {
  auto v = value(name);
  if (!v || v->empty()) return Error{ErrorCode::BadInput, "missing --" + name};
  return *v;
}

Result<double> Args::positive(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double x = std::stod(*v, &used);
    if (used == v->size() && x > 0 && std::isfinite(x)) return x;
  } catch (const std::exception&) {
  }
  return Error{ErrorCode::BadInput, "--" + name + " must be a positive number, not \"" + *v + "\""};
}

Result<std::optional<int>> Args::integer(const std::string& name, int min, int max) const {
  auto v = value(name);
  if (!v) return std::optional<int>();
  int number = 0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), number);
  if (ec != std::errc() || end != v->data() + v->size() || number < min || number > max) {
    return Error{ErrorCode::BadInput, "--" + name + " must be a whole number from " + std::to_string(min) +
                                          " to " + std::to_string(max) + ", not \"" + *v + "\""};
  }
  return std::optional<int>(number);
}

}  // namespace recto::cli
