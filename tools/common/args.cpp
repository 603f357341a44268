#include "common/args.h"

#include <iostream>
#include <utility>

namespace qmap::tool {

std::vector<std::string> arguments(int argc, char** argv) {
  return argc > 1 ? std::vector<std::string>(argv + 1, argv + argc) : std::vector<std::string>();
}

ArgParser& ArgParser::flag(std::vector<std::string> names, bool& on) {
  return add({std::move(names), false, "", nullptr, nullptr, &on});
}

ArgParser& ArgParser::option(std::vector<std::string> names, std::string needs, Accept accept) {
  return add({std::move(names), true, std::move(needs), std::move(accept), nullptr, nullptr});
}

ArgParser& ArgParser::checked_option(std::vector<std::string> names, std::string needs,
                                     Check check) {
  return add({std::move(names), true, std::move(needs), nullptr, std::move(check), nullptr});
}

ArgParser& ArgParser::add(Option option) {
  options_.push_back(std::move(option));
  return *this;
}

ArgParser& ArgParser::positional(Check take) {
  positional_ = std::move(take);
  return *this;
}

ArgParser& ArgParser::quote_unknown_options() {
  quote_unknown_ = true;
  return *this;
}

ArgParser& ArgParser::double_dash_ends_options() {
  double_dash_ = true;
  return *this;
}

const ArgParser::Option* ArgParser::find(const std::string& name) const {
  for (const Option& o : options_)
    for (const std::string& n : o.names)
      if (n == name) return &o;
  return nullptr;
}

ArgsStatus ArgParser::parse(const std::vector<std::string>& args) const {
  ArgsStatus s;
  auto fail = [&s](std::string message) {
    s.ok = false;
    s.error = std::move(message);
    return s;
  };
  auto take_positional = [&](const std::string& a) {
    return positional_ ? positional_(a) : "unexpected argument " + a;
  };
  bool options_ended = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool is_option = !options_ended && a.size() > 1 && a[0] == '-';
    if (!is_option) {
      if (std::string e = take_positional(a); !e.empty()) return fail(e);
    } else if (a == "-h" || a == "--help") {
      s.ok = true;
      s.help = true;
      return s;
    } else if (a == "--version") {
      s.ok = true;
      s.version = true;
      return s;
    } else if (a == "--" && double_dash_) {
      options_ended = true;
    } else if (const Option* o = find(a)) {
      if (!o->takes_value) {
        *o->on = true;
        continue;
      }
      if (i + 1 >= args.size()) return fail(a + " needs " + o->needs);
      const std::string& value = args[++i];
      if (o->accept && !o->accept(value)) return fail(a + " needs " + o->needs);
      if (o->check)
        if (std::string e = o->check(value); !e.empty()) return fail(e);
    } else {
      const char* q = quote_unknown_ ? "'" : "";
      return fail("unknown option " + (q + a) + q);
    }
  }
  s.ok = true;
  return s;
}

ArgParser::Accept store(std::string& target) {
  return [&target](const std::string& value) {
    target = value;
    return true;
  };
}

#ifndef QMAP_PROJECT_VERSION
#define QMAP_PROJECT_VERSION "unknown"
#endif

const char* project_version() { return QMAP_PROJECT_VERSION; }

std::optional<int> usage_exit(const char* program, bool ok, const std::string& error, bool help,
                              const char* usage, bool version) {
  if (!ok) {
    std::cerr << program << ": " << error << "\nTry '" << program << " --help'.\n";
    return kExitUsage;
  }
  if (help) {
    std::cout << usage;
    return 0;
  }
  if (version) {
    std::cout << program << " (povray-qmap) " << project_version() << "\n";
    return 0;
  }
  return std::nullopt;
}

}  // namespace qmap::tool
