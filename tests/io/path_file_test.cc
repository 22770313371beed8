#include "d2k/io/path_file.h"

#include <random>

#include <gtest/gtest.h>

#include "error_corpus.h"
#include "support/test_support.h"

namespace d2k {
namespace {

const std::string kData = std::string(D2K_SOURCE_DIR) + "/tests/data/path/";

std::string error_of(const std::string& text, bool use_same_tol) {
  return test::error_of([&] { parse_path_file(text, "p.txt", use_same_tol); });
}

// the tutorial's example as printed holds 15 numbers: its second point lacks one (the x = 0
// that mirrors the first point), so a strict reader must refuse it and say where
TEST(PathFile, TutorialExampleAsPrintedIsOneNumberShort) {
  try {
    read_path_file(kData + "tutorial_verbatim.txt", true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "expected via point 2's quaternion k component (a number), found end of file");
    EXPECT_EQ(e.where().line, 7);
    EXPECT_EQ(e.where().column, 1);
  }
}

TEST(PathFile, ReadsTheTutorialExampleWithItsMissingNumber) {
  const auto points = read_path_file(kData + "tutorial_corrected.txt", true);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0].stop);
  EXPECT_EQ(points[0].position, Eigen::Vector3d(0, -0.5, 1.5));
  EXPECT_EQ(points[0].orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_FALSE(points[0].tol.has_value());
  EXPECT_FALSE(points[0].angle_tol.has_value());
  EXPECT_FALSE(points[0].v_tol.has_value());
  EXPECT_TRUE(points[1].stop);
  EXPECT_EQ(points[1].position, Eigen::Vector3d(0, 0.5, 1.5));
  EXPECT_EQ(points[1].orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

TEST(PathFile, ReadsPerPointTolerancesAndNormalisesQuaternions) {
  const auto points = read_path_file(kData + "per_point_tolerances.txt", false);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_FALSE(points[0].stop);
  EXPECT_EQ(points[0].position, Eigen::Vector3d(0.4, 0, 0.8));
  EXPECT_EQ(*points[0].tol, 0.01);
  EXPECT_EQ(*points[0].angle_tol, 0.05);
  EXPECT_EQ(*points[0].v_tol, 0.1);

  EXPECT_TRUE(points[1].stop);
  EXPECT_EQ(points[1].position, Eigen::Vector3d(0.4, 0.3, 0.8));
  // 1 0 0 1 is a quarter turn about z
  EXPECT_NEAR(points[1].orientation.w(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(points[1].orientation.x(), 0);
  EXPECT_EQ(points[1].orientation.y(), 0);
  EXPECT_NEAR(points[1].orientation.z(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(*points[1].tol, 0.002);
  EXPECT_EQ(*points[1].angle_tol, 0.02);
  EXPECT_EQ(*points[1].v_tol, 0.01);

  // the third point sits on one line; 0 2 0 0 is a half turn about x
  EXPECT_FALSE(points[2].stop);
  EXPECT_EQ(points[2].position, Eigen::Vector3d(0.4, 0.3, 1.2));
  EXPECT_EQ(points[2].orientation.coeffs(), Eigen::Vector4d(1, 0, 0, 0));  // x y z w
  EXPECT_EQ(*points[2].tol, 0.01);
  EXPECT_EQ(*points[2].angle_tol, 0.1);
  EXPECT_EQ(*points[2].v_tol, 0.1);
}

TEST(PathFile, HashStartsACommentAndPlusSignsAndCrlfAreAccepted) {
  const auto points = parse_path_file("# approach\r\n0 +1 2 3e-1 # above the pallet\r\n1 0 0 0\r\n", "p.txt", true);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].position, Eigen::Vector3d(1, 2, 0.3));
}

TEST(PathFile, TooManyPointsIsAnError) {
  std::string text;
  text.reserve(static_cast<size_t>(kMaxViaPoints + 1) * 16);
  for (int i = 0; i <= kMaxViaPoints; ++i) text += "0 0 0 0 1 0 0 0\n";
  EXPECT_EQ(error_of(text, true),
            "p.txt:1000001:1: expected end of file after 1000000 via points (the most a path file may "
            "hold), found `0`");
}

TEST(PathFile, MissingFileIsAnInputError) {
  try {
    read_path_file(kData + "no_such_file.txt", true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "cannot open file for reading: No such file or directory");
  }
}

TEST(PathFile, EachMalformedFileGivesItsMessage) {
  const auto corpus = testing::load_corpus(kData + "bad");
  ASSERT_GE(corpus.size(), 10u);
  for (const auto& c : corpus) {
    SCOPED_TRACE(c.name);
    ASSERT_FALSE(c.expected.empty());
    const bool use_same_tol = c.options.count("use_same_tol") == 0 || c.options.at("use_same_tol") != "0";
    try {
      parse_path_file(c.text, c.name, use_same_tol);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.what(), c.expected);
    }
  }
}

// every prefix and many random corruptions of a valid file either read or throw InputError
TEST(PathFile, TruncatedAndCorruptedInputNeverCrashes) {
  const std::string good = read_text_file(kData + "per_point_tolerances.txt");
  for (size_t n = 0; n <= good.size(); ++n) {
    try {
      parse_path_file(good.substr(0, n), "p.txt", false);
    } catch (const InputError&) {
    }
  }
  std::mt19937 rng(7);
  const std::string alphabet = "0123456789.-+eE #\n\tx";
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text = good;
    for (int k = 0; k < 3; ++k) text[rng() % text.size()] = alphabet[rng() % alphabet.size()];
    try {
      for (const auto& p : parse_path_file(text, "p.txt", trial % 2 == 0)) {
        EXPECT_TRUE(p.position.allFinite());
        EXPECT_NEAR(p.orientation.norm(), 1, 1e-12);
      }
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace d2k
