// Every subcommand's words, checked before it runs: its --help text, a wrong number of positionals, a missing required
// option, an unknown option and an option without its value give the same bytes and exit codes as before the commands
// declared them in one CommandSpec each. data/help/<command>.txt hold the --help texts as the binary printed them
// before that change, and since then each deliberate change of a text (git log tests/cli/data/help).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_run.h"
#include "temp_dir.h"

namespace {

using test_support::CliRun;

const std::filesystem::path kHelpTexts = std::filesystem::path(MOCAPBLEND_SOURCE_DIR) / "tests/cli/data/help";

struct CommandWords {
  std::string name;
  std::vector<std::string> wrong_counts; // positionals (shell words) the command refuses
  std::string count_error;               // what it says then, after "mocapblend: error: "
  std::vector<std::string> with_value;   // its options that take a value
  std::vector<std::string> flags;        // its options without one
  // with positionals it takes and no option, the error naming the option it needs ("" when it needs none)
  std::string missing_option_error{};
};

const std::vector<std::string> kSolverOptions = {"--mode",      "--constraint",     "--damping",
                                                 "--smoothing", "--regularization", "--min-influence"};

std::vector<std::string> withSolverOptions(std::vector<std::string> names) {
  names.insert(names.end(), kSolverOptions.begin(), kSolverOptions.end());
  return names;
}

const std::vector<CommandWords>& commands() {
  static const std::vector<CommandWords> kCommands = {
      {"batch",
       {""},
       "batch: expected a PROJECT (see mocapblend batch --help)",
       withSolverOptions({"--out", "-j", "--format", "--tolerance"}),
       {},
       "batch: --out DIR is required"},
      {"convert",
       {"", "a b"},
       "convert: expected one TAKE",
       {"--out"},
       {},
       "convert: --out FILE.csv|FILE.trc is required"},
      {"export-masks",
       {"", "a b"},
       "export-masks: expected one PROJECT (see mocapblend export-masks --help)",
       {"--out"},
       {},
       "export-masks: --out DIR is required"},
      {"export-rig",
       {"", "a b"},
       "export-rig: expected one PROJECT (see mocapblend export-rig --help)",
       {"--out", "--mode"},
       {},
       "export-rig: --out DIR is required"},
      {"import-masks",
       {"", "a", "a b c"},
       "import-masks: expected PROJECT and DIR (see mocapblend import-masks --help)",
       {},
       {}},
      {"info", {"", "a b"}, "info: expected one PROJECT or TAKE", {}, {}},
      {"make-sample", {"", "a b"}, "make-sample: expected one DIR", {}, {}},
      {"marker-weights",
       {"", "a b"},
       "marker-weights: expected one PROJECT",
       {"--out"},
       {},
       "marker-weights: --out FILE.csv is required"},
      {"place-markers", {"", "a b"}, "place-markers: expected one PROJECT", {"--landmarks", "--out"}, {}},
      {"retarget",
       {"", "a b"},
       "retarget: expected one PROJECT (see mocapblend retarget --help)",
       withSolverOptions({"--take", "--out", "--tolerance"}),
       {"--livelink"},
       "retarget: --out FILE is required"},
      {"suggest-basis",
       {"", "a b"},
       "suggest-basis: expected one PROJECT",
       {"--take", "--shapes", "--min-score"},
       {"--write", "--rest-from-rig"},
       "suggest-basis: --take TAKE is required (the range-of-motion take to search)"},
      {"suggest-masks",
       {"", "a b"},
       "suggest-masks: expected one PROJECT",
       {"--regions", "--sides", "--feather", "--size", "--out", "--preview"},
       {"--write"},
       "suggest-masks: --regions K is required (how many regions to suggest, 1 to 32)"},
  };
  return kCommands;
}

// `run` failed with exactly this one error line, and printed nothing on stdout.
void expectError(const CliRun& run, const std::string& error, const std::string& words) {
  EXPECT_EQ(run.code, 1) << words;
  EXPECT_EQ(run.err, "mocapblend: error: " + error + "\n") << words;
  EXPECT_EQ(run.out, "") << words;
}

TEST(CliCommandWords, HelpPrintsTheSameTextAsBefore) {
  test_support::TempDir dir;
  for (const CommandWords& c : commands()) {
    SCOPED_TRACE(c.name);
    const std::string expected = test_support::readText(kHelpTexts / (c.name + ".txt"));
    ASSERT_FALSE(expected.empty()) << "no help text in " << (kHelpTexts / (c.name + ".txt"));
    // -h is --help, and --help wins over a wrong positional count
    for (const std::string words : {" --help", " -h", " a b c --help"}) {
      const CliRun run = test_support::mocapblend(c.name + words, dir);
      EXPECT_EQ(run.code, 0) << words;
      EXPECT_EQ(run.out, expected) << words;
      EXPECT_EQ(run.err, "") << words;
    }
  }
}

// `mocapblend --help` is built from the specs: data/help/mocapblend.txt is the text main.cpp held by hand before,
// with the one misaligned summary (suggest-masks) put in its column.
TEST(CliCommandWords, ToolHelpListsEveryCommandFromItsSpec) {
  test_support::TempDir dir;
  const std::string expected = test_support::readText(kHelpTexts / "mocapblend.txt");
  ASSERT_FALSE(expected.empty()) << "no help text in " << (kHelpTexts / "mocapblend.txt");
  for (const std::string words : {"--help", "-h", "help"}) {
    const CliRun run = test_support::mocapblend(words, dir);
    EXPECT_EQ(run.code, 0) << words;
    EXPECT_EQ(run.out, expected) << words;
    EXPECT_EQ(run.err, "") << words;
  }
  const CliRun bare = test_support::mocapblend("", dir);
  EXPECT_EQ(bare.code, 1);
  EXPECT_EQ(bare.err, expected);
  // one entry per command, each starting with its name, and each summary in the same column
  size_t entries = 0;
  for (size_t line = expected.find("\n  "); line != std::string::npos; line = expected.find("\n  ", line + 1)) {
    const std::string text = expected.substr(line + 3, expected.find('\n', line + 1) - line - 3);
    if (text.rfind("mocapblend ", 0) == 0 || text.rfind(' ', 0) == 0) continue; // the footer, a summary's 2nd line
    ++entries;
    EXPECT_EQ(text.find_first_not_of(' ', text.find("  ") + 1), 36u) << text;
  }
  EXPECT_EQ(entries, commands().size());
  for (const CommandWords& c : commands())
    EXPECT_NE(expected.find("\n  " + c.name + " "), std::string::npos) << c.name;
}

TEST(CliCommandWords, AWrongPositionalCountGivesTheSameError) {
  test_support::TempDir dir;
  for (const CommandWords& c : commands())
    for (const std::string& positionals : c.wrong_counts) {
      const std::string words = c.name + " " + positionals;
      expectError(test_support::mocapblend(words, dir), c.count_error, words);
    }
}

TEST(CliCommandWords, AMissingOptionGivesTheSameError) {
  test_support::TempDir dir;
  for (const CommandWords& c : commands())
    if (!c.missing_option_error.empty()) {
      const std::string words = c.name + " a";
      expectError(test_support::mocapblend(words, dir), c.missing_option_error, words);
    }
}

TEST(CliCommandWords, EveryOptionIsKnownAsBefore) {
  test_support::TempDir dir;
  for (const CommandWords& c : commands()) {
    // an option the command does not have, before or after --help
    expectError(test_support::mocapblend(c.name + " --bogus", dir), c.name + ": unknown option --bogus", c.name);
    expectError(test_support::mocapblend(c.name + " --bogus --help", dir), c.name + ": unknown option --bogus", c.name);
    // each value option, last, without its value
    for (const std::string& option : c.with_value)
      expectError(test_support::mocapblend(c.name + " " + option, dir), c.name + ": " + option + " needs a value",
                  c.name + " " + option);
    // a flag given a value is not that flag
    for (const std::string& flag : c.flags)
      expectError(test_support::mocapblend(c.name + " " + flag + "=1", dir), c.name + ": unknown option " + flag,
                  c.name + " " + flag);
  }
}

} // namespace
