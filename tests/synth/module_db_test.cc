#include "d2k/synth/module_db.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "d2k/model/module_type.h"
#include "fixtures.h"
#include "support/test_support.h"

namespace d2k {
namespace {

using testing::synth_data;

using test::error_of;

TEST(ModuleDB, ReadsEveryEntryWithItsRangesContextAndLocation) {
  const ModuleDB db = read_module_db(synth_data("module_db.l"));
  ASSERT_EQ(db.modules.size(), 10u);
  std::vector<std::string> types;
  for (const Module& m : db.modules) types.push_back(m.type);
  EXPECT_EQ(types, (std::vector<std::string>{"rightAngleJoint", "inlineRevolute", "offsetElbow", "prismaticTube",
                                             "hollowTube", "squarePrism", "simpleTool", "palletFork", "virtualBase",
                                             "fixedBase"}));
  const Module& joint = db.modules[0];
  EXPECT_EQ(joint.context, "revoluteJoint");
  ASSERT_EQ(joint.params.size(), 6u);
  EXPECT_EQ(joint.params[3], (Parameter{false, 0.05, 0.2, 3, 0}));
  EXPECT_EQ(joint.params[5], (Parameter{true, 0.003, 0.003, 1, 0}));
  EXPECT_TRUE(joint.attachments.empty());
  EXPECT_EQ(joint.where.str(), synth_data("module_db.l") + ":2:2");
  // an entry inside the list, spread over lines with comments holding parentheses
  const Module& prism = db.modules[5];
  EXPECT_EQ(prism.context, "");
  EXPECT_EQ(prism.params, (std::vector<Parameter>{{false, 0.1, 0.8, 3, 0}, {false, 0.2, 1.5, 3, 0}}));
  EXPECT_EQ(prism.where.str(), synth_data("module_db.l") + ":17:2");
  EXPECT_TRUE(db.modules[7].params.empty());
}

TEST(ModuleDB, ParsesTextNamedInMessages) {
  const ModuleDB db = parse_module_db("((palletFork nil ()))", "db.l");
  ASSERT_EQ(db.modules.size(), 1u);
  EXPECT_EQ(db.modules[0].type, "palletFork");
  EXPECT_EQ(error_of([] { parse_module_db("((palletFork nil ((0 1 0 var inherit 0))))", "db.l"); }),
            "db.l:1:18: expected `nil` attachments in a module database entry, found list");
}

// an empty list is a database with nothing to insert or substitute: the pm then changes only
// the kernel's parameters (tasks/arm_anchor)
TEST(ModuleDB, EmptyListHasNoModules) {
  EXPECT_TRUE(parse_module_db("; nothing\n()\n", "db.l").modules.empty());
  EXPECT_TRUE(parse_module_db("nil", "db.l").modules.empty());
  EXPECT_TRUE(read_module_db(D2K_SOURCE_DIR "/tasks/arm_anchor/moduleDB.l").modules.empty());
}

// each file's first line is `; expect: LINE:COL: message`
TEST(ModuleDB, MalformedCorpus) {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(synth_data("bad"))) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  ASSERT_GE(paths.size(), 13u);
  for (const auto& path : paths) {
    SCOPED_TRACE(path.string());
    const std::string text = read_text_file(path.string());
    const std::string tag = "; expect: ";
    ASSERT_EQ(text.compare(0, tag.size(), tag), 0);
    const std::string expected = path.string() + ":" + text.substr(tag.size(), text.find('\n') - tag.size());
    EXPECT_EQ(error_of([&] { read_module_db(path.string()); }), expected);
  }
}

TEST(ModuleDB, RefusesMissingAndOversizedFiles) {
  EXPECT_EQ(error_of([] { read_module_db("/nonexistent/db.l"); }), "/nonexistent/db.l: cannot open file for reading: No such file or directory");
  const std::string big(kMaxModuleDBFileBytes + 1, ' ');
  EXPECT_EQ(error_of([&] { parse_module_db(big, "big.l"); }),
            "big.l: expected a module database of at most 1048576 bytes, found 1048577 bytes");
}

TEST(ModuleDB, RefusesTooManyEntries) {
  std::string text = "(";
  for (std::size_t i = 0; i <= kMaxModuleDBEntries; ++i) text += "(palletFork nil nil)";
  text += ")";
  EXPECT_EQ(error_of([&] { parse_module_db(text, "many.l"); }),
            "many.l:1:20002: expected at most 1000 modules in the module database, found more");
}

// truncated text either reads or throws InputError, never anything else
TEST(ModuleDB, TruncatedTextOnlyEverThrowsInputError) {
  const std::string good = read_text_file(synth_data("module_db.l"));
  for (std::size_t n = 0; n <= good.size(); ++n) {
    try {
      parse_module_db(good.substr(0, n), "t.l");
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace d2k
