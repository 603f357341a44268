// Command lines of the qmap tools: one small parser, so that qmap-compare, qmap-mesh and
// qmap-video read their arguments (and word their errors) the same way.
//
// Arguments are taken in order. `-h`, `--help` or `--version` stops the parse at once
// (whatever follows is not looked at); an error stops it at the argument that caused it. An argument that
// starts with '-' and is longer than one character is an option; "-" alone is a positional
// argument. Each option is spelled out in full, its value is the next argument (never
// `--opt=value`), and an option given twice takes its last value. Messages name the option
// as it was spelled: "-o needs a file name", "--output needs a file name".
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace qmap::tool {

// The command line of main() without the program name.
std::vector<std::string> arguments(int argc, char** argv);

// How a parse ended.
struct ArgsStatus {
  bool ok = false;    // every argument was accepted (or --help was given)
  bool help = false;  // -h or --help was given
  bool version = false;  // --version was given
  std::string error;  // why not ok: one line, without the program's name
};

class ArgParser {
 public:
  // Accepts an option's value (true) or rejects it (false): "NAME needs <needs>".
  using Accept = std::function<bool(const std::string& value)>;
  // Takes a value or an argument: "" accepts it, anything else is the whole error message.
  using Check = std::function<std::string(const std::string& value)>;

  // NAME (any of `names`) without a value: sets `on`.
  ArgParser& flag(std::vector<std::string> names, bool& on);
  // NAME VALUE. Without a value (NAME is the last argument), or when `accept` rejects it,
  // the error is "NAME needs <needs>", e.g. "--bins needs a number".
  ArgParser& option(std::vector<std::string> names, std::string needs, Accept accept);
  // NAME VALUE whose bad values have messages of their own, from `check`. Without a value
  // the error is still "NAME needs <needs>".
  ArgParser& checked_option(std::vector<std::string> names, std::string needs, Check check);
  // Every positional argument, in order (default: each one is an error).
  ArgParser& positional(Check take);
  // An unknown option is "unknown option --x" by default, "unknown option '--x'" with this.
  ArgParser& quote_unknown_options();
  // "--" ends the options: every argument after it is positional (default: "--" is unknown).
  ArgParser& double_dash_ends_options();

  ArgsStatus parse(const std::vector<std::string>& args) const;

 private:
  struct Option {
    std::vector<std::string> names;
    bool takes_value = false;
    std::string needs;
    Accept accept;       // option()
    Check check;         // checked_option()
    bool* on = nullptr;  // flag()
  };
  ArgParser& add(Option option);
  const Option* find(const std::string& name) const;

  std::vector<Option> options_;
  Check positional_;
  bool quote_unknown_ = false;
  bool double_dash_ = false;
};

// An ArgParser::Accept that stores the value as given (any text, even an empty one).
ArgParser::Accept store(std::string& target);

// A tool's parsed command line: its options, or why there are none.
template <class Options>
struct Parsed {
  bool ok = false;
  bool version = false;  // --version was given
  std::string error;
  Options options;  // Options has a `bool help`

  // Takes an ArgParser's verdict. True when the tool's own checks of the whole command line
  // should follow: no error and no --help. `if (!r.take(parser.parse(args))) return r;`
  bool take(const ArgsStatus& status) {
    ok = status.ok;
    error = status.error;
    options.help = status.help;
    version = status.version;
    return ok && !status.help && !status.version;
  }
  // Fails with `message`: `return r.fail("no input file");`
  Parsed& fail(std::string message) {
    ok = false;
    error = std::move(message);
    return *this;
  }
};

// What main() does first with a Parsed<Options>: a bad command line prints two lines to
// stderr, GNU style, "PROGRAM: ERROR" and "Try 'PROGRAM --help'.", and gives kExitUsage;
// --help prints the usage to stdout and gives 0; --version prints
// "PROGRAM (povray-qmap) VERSION" (the project's version, from CMake) and gives 0.
// Otherwise (the run goes on) it gives nothing.
constexpr int kExitUsage = 2;
std::optional<int> usage_exit(const char* program, bool ok, const std::string& error, bool help,
                              const char* usage, bool version = false);
template <class Options>
std::optional<int> usage_exit(const char* program, const Parsed<Options>& parsed,
                              const char* usage) {
  return usage_exit(program, parsed.ok, parsed.error, parsed.options.help, usage,
                    parsed.version);
}
// The project's version, e.g. "0.1.0".
const char* project_version();

}  // namespace qmap::tool
