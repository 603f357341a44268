#include "common/args.h"

#include <gtest/gtest.h>

#include <sstream>

namespace qmap::tool {
namespace {

struct Opts {
  bool verbose = false;
  std::string out;
  int count = 0;
  std::vector<std::string> files;
  bool help = false;  // for Parsed<Opts>
};

// A parser for Opts: -v/--verbose, -o/--output FILE, --count N (1..9, own message).
ArgParser parser_for(Opts& o) {
  using Value = const std::string&;
  ArgParser p;
  p.flag({"-v", "--verbose"}, o.verbose);
  p.option({"-o", "--output"}, "a file name", [&o](Value v) {
    o.out = v;
    return !v.empty();
  });
  p.checked_option({"--count"}, "a number", [&o](Value v) {
    if (v.size() != 1 || v[0] < '1' || v[0] > '9') return "--count: '" + v + "' is not 1..9";
    o.count = v[0] - '0';
    return std::string();
  });
  p.positional([&o](Value a) {
    o.files.push_back(a);
    return std::string();
  });
  return p;
}

ArgsStatus parse(Opts& o, const std::vector<std::string>& args) {
  return parser_for(o).parse(args);
}

TEST(ArgParser, TakesOptionsAndPositionalsInAnyOrder) {
  Opts o;
  const ArgsStatus s = parse(o, {"a", "-o", "x.png", "b", "--verbose", "--count", "3", "-"});
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_FALSE(s.help);
  EXPECT_TRUE(o.verbose);
  EXPECT_EQ(o.out, "x.png");
  EXPECT_EQ(o.count, 3);
  EXPECT_EQ(o.files, (std::vector<std::string>{"a", "b", "-"}));  // "-" alone is positional
}

TEST(ArgParser, NothingGivenIsFine) {
  Opts o;
  EXPECT_TRUE(parse(o, {}).ok);
  EXPECT_FALSE(o.verbose);
  EXPECT_TRUE(o.files.empty());
}

TEST(ArgParser, LastValueWinsAndValuesMayStartWithADash) {
  Opts o;
  ASSERT_TRUE(parse(o, {"-o", "a", "--output", "-b"}).ok);
  EXPECT_EQ(o.out, "-b");
}

TEST(ArgParser, MissingValueNamesTheOptionAsSpelled) {
  Opts o;
  EXPECT_EQ(parse(o, {"-o"}).error, "-o needs a file name");
  EXPECT_EQ(parse(o, {"--output"}).error, "--output needs a file name");
  EXPECT_EQ(parse(o, {"a", "--count"}).error, "--count needs a number");
  EXPECT_FALSE(parse(o, {"--count"}).ok);
}

TEST(ArgParser, RejectedValues) {
  Opts o;
  // option(): the value rejected; checked_option(): the Check's words; the first error counts
  EXPECT_EQ(parse(o, {"--output", ""}).error, "--output needs a file name");
  EXPECT_EQ(parse(o, {"--count", "12"}).error, "--count: '12' is not 1..9");
  EXPECT_EQ(parse(o, {"--count", "0", "-o"}).error, "--count: '0' is not 1..9");
}

TEST(ArgParser, HelpStopsTheParse) {
  Opts o;
  for (const char* h : {"-h", "--help"}) {
    o = Opts();
    const ArgsStatus s = parse(o, {"a", h, "--bogus", "-o"});  // what follows is not read
    EXPECT_TRUE(s.ok) << h << ": " << s.error;
    EXPECT_TRUE(s.help) << h;
    EXPECT_EQ(o.files, std::vector<std::string>{"a"});
  }
  const ArgsStatus bad_first = parse(o, {"--bogus", "--help"});
  EXPECT_FALSE(bad_first.ok);
  EXPECT_FALSE(bad_first.help);
}

TEST(ArgParser, UnknownOptions) {
  Opts o;
  EXPECT_EQ(parse(o, {"--what"}).error, "unknown option --what");
  EXPECT_EQ(parse(o, {"-x"}).error, "unknown option -x");
  EXPECT_EQ(parse(o, {"--"}).error, "unknown option --");  // "--" is not special by default
  ArgParser quoted = parser_for(o);
  quoted.quote_unknown_options();
  EXPECT_EQ(quoted.parse({"--what"}).error, "unknown option '--what'");
}

TEST(ArgParser, DoubleDashEndsTheOptions) {
  Opts o;
  ArgParser p = parser_for(o);
  p.double_dash_ends_options();
  const ArgsStatus s = p.parse({"-v", "a", "--", "-o", "--help", "--", "b"});
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_FALSE(s.help);
  EXPECT_TRUE(o.out.empty());
  EXPECT_EQ(o.files, (std::vector<std::string>{"a", "-o", "--help", "--", "b"}));
}

TEST(ArgParser, PositionalsCanBeRefused) {
  bool flag = false;
  ArgParser none;
  none.flag({"--f"}, flag);
  EXPECT_EQ(none.parse({"--f", "x"}).error, "unexpected argument x");
  EXPECT_TRUE(flag);
  ArgParser one;
  std::string input;
  one.positional([&](const std::string& a) {
    if (!input.empty()) return "more than one input (" + input + ", " + a + ")";
    input = a;
    return std::string();
  });
  EXPECT_TRUE(one.parse({"a"}).ok);
  input.clear();
  EXPECT_EQ(one.parse({"a", "b"}).error, "more than one input (a, b)");
}

TEST(Arguments, DropTheProgramName) {
  char prog[] = "prog", a[] = "a", b[] = "--b";
  char* argv[] = {prog, a, b, nullptr};
  EXPECT_EQ(arguments(3, argv), (std::vector<std::string>{"a", "--b"}));
  EXPECT_TRUE(arguments(1, argv).empty());
  EXPECT_TRUE(arguments(0, argv).empty());
}

// Runs usage_exit with std::cout and std::cerr captured.
struct Captured {
  std::optional<int> status;
  std::string out, err;
};
Captured usage_exit_of(bool ok, const std::string& error, bool help, bool version = false) {
  std::ostringstream out, err;
  std::streambuf* const old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* const old_err = std::cerr.rdbuf(err.rdbuf());
  Captured c;
  c.status = usage_exit("qmap-x", ok, error, help, "usage: qmap-x FILE\n", version);
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  c.out = out.str();
  c.err = err.str();
  return c;
}

TEST(UsageExit, BadCommandLineGivesOneLineAndTryHelpOnStderrAndStatus2) {
  const Captured c = usage_exit_of(false, "no input", false);
  EXPECT_EQ(c.status, std::optional<int>(kExitUsage));
  EXPECT_EQ(kExitUsage, 2);
  EXPECT_EQ(c.err, "qmap-x: no input\nTry 'qmap-x --help'.\n");
  EXPECT_EQ(c.out, "");
}

TEST(UsageExit, VersionGivesTheProjectVersionOnStdoutAndStatus0) {
  const Captured c = usage_exit_of(true, "", false, true);
  EXPECT_EQ(c.status, std::optional<int>(0));
  EXPECT_EQ(c.out, std::string("qmap-x (povray-qmap) ") + project_version() + "\n");
  EXPECT_NE(std::string(project_version()), "unknown");  // CMake's PROJECT_VERSION
  EXPECT_EQ(c.err, "");
}

TEST(ArgParser, VersionStopsTheParse) {
  bool flag = false;
  ArgParser p;
  p.flag({"--on"}, flag);
  const ArgsStatus s = p.parse({"--version", "--bogus"});
  EXPECT_TRUE(s.ok);
  EXPECT_TRUE(s.version);
  EXPECT_FALSE(s.help);
  Parsed<Opts> parsed;
  EXPECT_FALSE(parsed.take(s));
  EXPECT_TRUE(parsed.version);
}

TEST(UsageExit, HelpGivesTheUsageOnStdoutAndStatus0) {
  const Captured c = usage_exit_of(true, "", true);
  EXPECT_EQ(c.status, std::optional<int>(0));
  EXPECT_EQ(c.out, "usage: qmap-x FILE\n");
  EXPECT_EQ(c.err, "");
}

TEST(UsageExit, AGoodCommandLineGoesOn) {
  const Captured c = usage_exit_of(true, "", false);
  EXPECT_FALSE(c.status.has_value());
  EXPECT_EQ(c.out + c.err, "");
  Parsed<Opts> parsed;  // the template reads ok, error and options.help
  parsed.ok = true;
  EXPECT_FALSE(usage_exit("qmap-x", parsed, "usage\n").has_value());
}

}  // namespace
}  // namespace qmap::tool
