// d2k report on a tiny synthesis run made here (tests/data/synth_run/pm.p, about 7 s): the page
// parses as XML, has one plot per metric, group, metric pair and module usage, labels its axes
// with units, embeds renders that decode as PNG, and links to files that exist.
#include "d2k/report/run_report.h"

#include <gtest/gtest.h>
#include <png.h>
#include <tinyxml2.h>

#include <filesystem>
#include <functional>

#include "d2k/io/configuration_file.h"
#include "d2k/io/input_error.h"
#include "d2k/synth/synthesizer.h"
#include "support/test_support.h"

namespace d2k {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

using test::CommandResult;
using test::d2k_command;

// the run every test reads: made once
class Report : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir("report_test");
    SynthOptions o;
    o.seed = 7;
    o.threads = 2;
    o.out_dir = scratch("run").string();
    o.progress = false;
    synthesize(D2K_SOURCE_DIR "/tests/data/synth_run/pm.p", o);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path run() { return *dir_ / "run"; }
  // an empty folder beside the run
  static fs::path scratch(const std::string& name) { return dir_->folder(name); }

 private:
  static test::ScratchDir* dir_;
};
test::ScratchDir* Report::dir_ = nullptr;

// every element below e, depth first
void walk(const XMLElement* e, const std::function<void(const XMLElement*)>& f) {
  for (; e; e = e->NextSiblingElement()) {
    f(e);
    walk(e->FirstChildElement(), f);
  }
}

// the page as XML: everything after the doctype line
void parse(const std::string& html, tinyxml2::XMLDocument& doc) {
  ASSERT_EQ(html.rfind("<!DOCTYPE html>\n", 0), 0u);
  ASSERT_EQ(doc.Parse(html.c_str() + html.find('\n') + 1), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
}

std::string base64_decode(const std::string& s) {
  auto digit = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    v = (v << 6) | static_cast<unsigned>(digit(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((v >> bits) & 0xff);
    }
  }
  return out;
}

// decodes a PNG fully; its size, or 0x0 when it does not decode
std::pair<int, int> png_size(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return {0, 0};
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return {0, 0};
  return {static_cast<int>(image.width), static_cast<int>(image.height)};
}

TEST_F(Report, PageHasEveryPlotLabelledRendersThatDecodeAndLinksThatResolve) {
  const fs::path html_file = run() / "report.html";
  const CommandResult r = d2k_command("report " + run().string() + " -o " + html_file.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string html = read_text_file(html_file.string());
  tinyxml2::XMLDocument doc;
  parse(html, doc);

  int svgs = 0, figures = 0;
  std::vector<std::string> axis_labels, images, links;
  walk(doc.RootElement(), [&](const XMLElement* e) {
    const std::string name = e->Name();
    svgs += name == "svg";
    figures += name == "figure";
    const char* cls = e->Attribute("class");
    if (name == "text" && cls && std::string(cls) == "axis-label" && e->GetText()) axis_labels.push_back(e->GetText());
    if (name == "img") images.push_back(e->Attribute("src"));
    if (name == "a") links.push_back(e->Attribute("href"));
    // nothing to fetch: no scripts, and the one link is the empty icon
    if (name == "script" || name == "link") {
      EXPECT_TRUE(name == "link" && std::string(e->Attribute("href")) == "data:,");
    }
  });
  // 3 metrics, the group plot, 3 metric pairs, module usage
  EXPECT_EQ(svgs, 8);
  EXPECT_EQ(figures, 8);
  auto count = [&](const std::string& label) { return std::count(axis_labels.begin(), axis_labels.end(), label); };
  EXPECT_EQ(count("evaluation"), 5);
  EXPECT_EQ(count("pathCompletionMetric [-]"), 3);          // its plot, and x of two pairs
  EXPECT_EQ(count("actuatorSaturationMetric.MAX [-]"), 3);
  EXPECT_EQ(count("massMetric [kg]"), 3);
  EXPECT_EQ(count("requirement group [-]"), 1);
  EXPECT_EQ(count("modules per design (window mean) [-]"), 1);

  // one card per design of optimal.l, each with its render, its .l and its MJCF
  const auto optimal = read_population((run() / "optimal.l").string());
  ASSERT_FALSE(optimal.empty());
  EXPECT_EQ(images.size(), optimal.size());
  for (const auto& src : images) {
    ASSERT_EQ(src.rfind("data:image/png;base64,", 0), 0u);
    EXPECT_EQ(png_size(base64_decode(src.substr(22))), std::make_pair(480, 360));
  }
  EXPECT_EQ(links.size(), 2 * optimal.size());
  for (const auto& href : links) {
    EXPECT_TRUE(fs::path(href).is_relative()) << href;
    EXPECT_TRUE(fs::is_regular_file(run() / href)) << href;
    EXPECT_EQ(href.rfind("optimal/design", 0), 0u) << href;
  }
  for (const char* section : {"id=\"metrics\"", "id=\"groups\"", "id=\"pareto\"", "id=\"modules\"", "id=\"designs\""}) {
    EXPECT_NE(html.find(section), std::string::npos) << section;
  }
  EXPECT_NE(html.find("<td>mass</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>degrees of freedom</td>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"mtype\">fixedBase</span>"), std::string::npos);
}

TEST_F(Report, LinksAreRelativeToTheFolderOfThePage) {
  const fs::path elsewhere = scratch("elsewhere") / "sub" / "r.html";
  const CommandResult r =
      d2k_command("report " + run().string() + " -o " + elsewhere.string() + " --no-render --pairs 1");
  ASSERT_EQ(r.status, 0) << r.out;
  tinyxml2::XMLDocument doc;
  parse(read_text_file(elsewhere.string()), doc);
  int svgs = 0, images = 0, links = 0;
  walk(doc.RootElement(), [&](const XMLElement* e) {
    svgs += std::string(e->Name()) == "svg";
    images += std::string(e->Name()) == "img";
    if (std::string(e->Name()) != "a") return;
    ++links;
    const std::string href = e->Attribute("href");
    EXPECT_EQ(href.rfind("../../run/optimal/design", 0), 0u) << href;
    EXPECT_TRUE(fs::is_regular_file(elsewhere.parent_path() / href)) << href;
  });
  EXPECT_EQ(svgs, 3 + 1 + 1 + 1);
  EXPECT_EQ(images, 0);
  EXPECT_GT(links, 0);
}

TEST_F(Report, RunFolderWithoutItsPmFileOrWithOtherMetrics) {
  const fs::path bare = scratch("bare");
  for (const char* f : {"evaluations.csv", "optimal.l"}) fs::copy_file(run() / f, bare / f);
  CommandResult r = d2k_command("report " + bare.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, bare.string() + ": expected the run's pm p-file pm.p in the run folder (d2k synth writes it; or name "
                                   "it with --pm), found none\n");

  // a pm p-file with two of the three metrics
  std::string pm = read_text_file((run() / "pm.p").string());
  pm.replace(pm.find("int numMetrics = 3;"), 19, "int numMetrics = 2;");
  write_file_atomically((bare / "pm.p").string(), pm);
  r = d2k_command("report " + bare.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, (bare / "evaluations.csv").string() + ":1: expected 2 metric columns as in the pm p-file, found 3\n");

  r = d2k_command("report " + (bare / "nothing").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("d2k report: expected a run folder, found no folder"), std::string::npos) << r.out;
}

// d2k view of an optimal design on the run's task shows the very MJCF the run exported
TEST_F(Report, ViewOfAnOptimalDesignLoadsTheExportedMjcf) {
  fs::path design;
  for (const auto& f : fs::directory_iterator(run() / "optimal"))
    if (f.path().extension() == ".l") design = f.path();
  ASSERT_FALSE(design.empty());
  const fs::path view = scratch("view");
  const CommandResult r = d2k_command("view " + design.string() +
                                      " --task " D2K_SOURCE_DIR "/tests/data/synth_run/eval.p -o " + view.string());
  ASSERT_EQ(r.status, 0) << r.out;
  fs::path xml = design;
  xml.replace_extension(".xml");
  EXPECT_EQ(read_text_file((view / "model.xml").string()), read_text_file(xml.string()));
}

TEST_F(Report, LibraryGivesThePageWithoutRenders) {
  ReportOptions o;
  o.render = false;
  o.max_pairs = 0;
  const std::string html = make_run_report(run().string(), run().string(), o);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("--pairs 0: no pairs plotted"), std::string::npos);
}

}  // namespace
}  // namespace d2k
