// The MERL reader (header, size, truncation, NaN and missing entries, scale
// factors), the cell index of the half/difference parametrisation, and the
// tabulated sampling cache (magic, version, source hash).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "measured/merl_lookup.hpp"
#include "measured/merl_table.hpp"
#include "measured/mit_table.hpp"
#include "measured/tabulated_sampling.hpp"

using namespace ibl;
using namespace ibl::measured;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::string& bytes) {
  try {
    parseMerlBytes("x.binary", bytes);
  } catch (const ToolError& e) {
    EXPECT_EQ(e.file(), "x.binary");
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);  // one line
    return e.what();
  }
  return "";
}

// A valid file whose raw values are 1 everywhere.
std::string onesFile() {
  return merlBytes(std::vector<float>(kMerlCells * 3, 0.0f));
}

void setRaw(std::string& b, int channel, std::size_t cell, double v) {
  std::memcpy(b.data() + 12 + (channel * kMerlCells + cell) * 8, &v, 8);
}

std::array<float, 3> unit(double theta, double phi) {
  return {static_cast<float>(std::sin(theta) * std::cos(phi)), static_cast<float>(std::sin(theta) * std::sin(phi)),
          static_cast<float>(std::cos(theta))};
}

}  // namespace

TEST(MerlReader, RejectsAShortHeader) {
  EXPECT_NE(errorOf("abc").find("shorter than its 12-byte header"), std::string::npos);
}

TEST(MerlReader, RejectsWrongDimensions) {
  std::string b = onesFile();
  const std::int32_t dims[3] = {90, 90, 360};
  std::memcpy(b.data(), dims, 12);
  EXPECT_NE(errorOf(b).find("header dimensions 90 x 90 x 360"), std::string::npos);
  const std::int32_t negative[3] = {-90, -90, 180};  // product right, signs wrong
  std::memcpy(b.data(), negative, 12);
  EXPECT_NE(errorOf(b).find("header dimensions"), std::string::npos);
}

TEST(MerlReader, AcceptsAnyOrderOfTheDimensions) {
  std::string b = onesFile();
  const std::int32_t dims[3] = {180, 90, 90};
  std::memcpy(b.data(), dims, 12);
  EXPECT_EQ(errorOf(b), "");
}

TEST(MerlReader, RejectsTruncatedAndOverlongFiles) {
  const std::string b = onesFile();
  EXPECT_NE(errorOf(b.substr(0, b.size() - 1)).find("truncated"), std::string::npos);
  EXPECT_NE(errorOf(b.substr(0, 100)).find("truncated"), std::string::npos);
  EXPECT_NE(errorOf(b + "x").find("1 bytes after the table"), std::string::npos);
}

TEST(MerlReader, RejectsNaNAndInfiniteEntriesNamingTheCell) {
  std::string b = onesFile();
  setRaw(b, 1, merlCell(3, 4, 5), std::numeric_limits<double>::quiet_NaN());
  const std::string e = errorOf(b);
  EXPECT_NE(e.find("NaN entry in the green plane"), std::string::npos) << e;
  EXPECT_NE(e.find("theta_h 3, theta_d 4, phi_d 5"), std::string::npos) << e;
  std::string c = onesFile();
  setRaw(c, 2, 7, std::numeric_limits<double>::infinity());
  EXPECT_NE(errorOf(c).find("infinite entry in the blue plane"), std::string::npos);
}

TEST(MerlReader, AppliesTheChannelScalesAndCountsMissingEntries) {
  std::string b = onesFile();
  const std::size_t k = merlCell(10, 20, 30);
  setRaw(b, 0, k, 1500.0);
  setRaw(b, 1, k, 1500.0);
  setRaw(b, 2, k, 1500.0);
  setRaw(b, 0, 0, -1.0);
  setRaw(b, 2, 0, -0.5);
  const MerlTable t = parseMerlBytes("x.binary", b);
  EXPECT_FLOAT_EQ(t.rgb[k * 3], 1.0f);
  EXPECT_FLOAT_EQ(t.rgb[k * 3 + 1], 1.15f);
  EXPECT_FLOAT_EQ(t.rgb[k * 3 + 2], 1.66f);
  EXPECT_EQ(t.missing, 2u);
  EXPECT_EQ(t.rgb[0], 0.0f);
  EXPECT_EQ(t.rgb[2], 0.0f);
}

TEST(MerlReader, RoundTripsTablesAndMarksNegativesMissing) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 5.0f);
  std::vector<float> rgb(kMerlCells * 3);
  for (float& v : rgb) v = u(rng);
  rgb[17] = -1.0f;
  const MerlTable t = parseMerlBytes("x.binary", merlBytes(rgb));
  EXPECT_EQ(t.missing, 1u);
  for (std::size_t i = 0; i < rgb.size(); ++i)
    ASSERT_NEAR(t.rgb[i], i == 17 ? 0.0f : rgb[i], 1e-6f * (1 + rgb[i])) << i;
}

TEST(MerlReader, ReadsAFileAndNamesMissingOnes) {
  const fs::path p = fs::temp_directory_path() / ("merl_" + std::to_string(::getpid()) + ".binary");
  writeMerlFile(p.string(), std::vector<float>(kMerlCells * 3, 0.25f));
  EXPECT_EQ(fs::file_size(p), kMerlFileBytes);
  EXPECT_FLOAT_EQ(readMerlFile(p.string()).rgb[5], 0.25f);
  fs::remove(p);
  try {
    readMerlFile(p.string());
    FAIL();
  } catch (const ToolError& e) {
    EXPECT_EQ(e.file(), p.string());
  }
}

TEST(MerlLookup, CellsOfKnownDirections) {
  // Normal incidence both ways: H = N, D = N.
  auto c = merlCellOf({0, 0, 1}, {0, 0, 1});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->thetaH, 0);
  EXPECT_EQ(c->thetaD, 0);
  // Mirror pair at 40.5 degrees: H = N, theta_d = 40.5 degrees -> index 40 (not at an edge).
  c = merlCellOf(unit(40.5 * M_PI / 180, 0.3), unit(40.5 * M_PI / 180, 0.3 + M_PI));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->thetaH, 0);
  EXPECT_EQ(c->thetaD, 40);
  // L = V at theta: H = L, theta_h = theta, theta_d = 0; index 90 sqrt(theta / 90 deg).
  for (double deg : {1.3, 10.4, 22.7, 45.3, 70.1, 88.6}) {
    c = merlCellOf(unit(deg * M_PI / 180, 1.0), unit(deg * M_PI / 180, 1.0));
    ASSERT_TRUE(c);
    EXPECT_EQ(c->thetaH, static_cast<int>(90 * std::sqrt(deg / 90))) << deg;
    EXPECT_EQ(c->thetaD, 0);
  }
  EXPECT_FALSE(merlCellOf({0, 0.6f, -0.8f}, {0, 0, 1}));
  EXPECT_FALSE(merlCellOf({0, 0, 1}, {0.6f, 0, -0.8f}));
}

TEST(MerlLookup, IsReciprocalAndIsotropic) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 20000; ++n) {
    const double tl = std::acos(u(rng)), tv = std::acos(u(rng)), pl = 2 * M_PI * u(rng), pv = 2 * M_PI * u(rng);
    const auto a = merlCellOf(unit(tl, pl), unit(tv, pv)), b = merlCellOf(unit(tv, pv), unit(tl, pl));
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(a->thetaH == b->thetaH && a->thetaD == b->thetaD && a->phiD == b->phiD) << n;
  }
}

TEST(MerlLookup, CellCentresMapBackToTheirCells) {
  int outside = 0;
  for (int i = 0; i < kMerlThetaH; ++i)
    for (int j = 0; j < kMerlThetaD; j += 7)
      for (int k = 0; k < kMerlPhiD; k += 13) {
        std::array<double, 3> l, v;
        merlDirections(merlCellCentre(i + 0.5, j + 0.5, k + 0.5), l, v);
        if (l[2] <= 0 || v[2] <= 0) {
          ++outside;
          continue;
        }
        const auto c = merlCellOf({float(l[0]), float(l[1]), float(l[2])}, {float(v[0]), float(v[1]), float(v[2])});
        ASSERT_TRUE(c);
        EXPECT_EQ(c->thetaH, i);
        EXPECT_EQ(c->thetaD, j);
        EXPECT_EQ(c->phiD, k);
      }
  EXPECT_GT(outside, 0);  // grazing cells below the horizon exist, and are skipped
}

TEST(TabulatedSamplingCache, RoundTripsAndRefusesWhatDoesNotFit) {
  MerlTable t;
  t.rgb.assign(kMerlCells * 3, 0.1f);
  t.hash = 42;
  const TabulatedSampling s = buildTabulatedSampling(t);
  for (int k = 0; k < kViewBins; ++k) EXPECT_FLOAT_EQ(s.cdf[k * (kCellsPerView + 1) + kCellsPerView], 1.0f);
  const fs::path p = fs::temp_directory_path() / ("tab_" + std::to_string(::getpid()) + ".sampling");
  writeTabulatedSampling(p.string(), s);
  const TabulatedSampling r = readTabulatedSampling(p.string(), 42, "t.binary");
  EXPECT_EQ(r.hash(), s.hash());
  auto refusal = [&](std::uint64_t hash) {
    try {
      readTabulatedSampling(p.string(), hash, "t.binary");
    } catch (const ToolError& e) {
      EXPECT_EQ(e.file(), p.string());
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal(43).find("built from another table than t.binary"), std::string::npos);
  EXPECT_NE(refusal(43).find("rebuilds it"), std::string::npos);
  std::string bytes;
  {
    std::ifstream in(p, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[8] = 99;  // version
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_NE(refusal(42).find("format version 99"), std::string::npos);
  bytes[0] = 'X';
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_NE(refusal(42).find("wrong magic"), std::string::npos);
  std::ofstream(p, std::ios::binary).write(bytes.data(), 20);
  EXPECT_NE(refusal(42).find("wrong magic"), std::string::npos);
  fs::remove(p);
}

// ---- MIT CSAIL anisotropic .dat ----

namespace {
std::string mitErrorOf(const std::string& bytes) {
  try {
    parseMitBytes("x.dat", bytes);
  } catch (const ToolError& e) {
    EXPECT_EQ(e.file(), "x.dat");
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MitReader, ValidatesTheHeaderAndTheSize) {
  const MitDims d{2, 3, 4, 5};
  std::vector<float> rgb(d.cells() * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = 0.01f * float(i);
  rgb[7] = -1;
  const std::string good = mitBytes(d, rgb);
  EXPECT_EQ(good.size(), kMitHeaderBytes + d.cells() * 12);
  const MitTable t = parseMitBytes("x.dat", good);
  EXPECT_EQ(t.dims.phiIn, 5);
  EXPECT_EQ(t.missing, 1u);
  for (std::size_t i = 0; i < rgb.size(); ++i) EXPECT_FLOAT_EQ(t.rgb[i], i == 7 ? 0.0f : rgb[i]);
  auto withField = [&](int field, std::int32_t v) {
    std::string b = good;
    std::memcpy(b.data() + 4 * field, &v, 4);
    return mitErrorOf(b);
  };
  EXPECT_NE(withField(2, 0).find("bin count 0 in header field 2"), std::string::npos);
  EXPECT_NE(withField(6, 0).find("parametrisation 0"), std::string::npos);
  EXPECT_NE(withField(7, 1).find("binning 1"), std::string::npos);
  EXPECT_NE(withField(9, 1).find("half_data 1"), std::string::npos);
  EXPECT_NE(withField(10, 1).find("1 channels"), std::string::npos);
  EXPECT_NE(withField(3, 6).find("truncated"), std::string::npos);
  EXPECT_NE(mitErrorOf(good + "abcd").find("4 bytes after the table"), std::string::npos);
  EXPECT_NE(mitErrorOf(good.substr(0, 10)).find("64-byte header"), std::string::npos);
  std::string nan = good;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + kMitHeaderBytes + (d.cells() + 3) * 4, &q, 4);
  EXPECT_NE(mitErrorOf(nan).find("NaN entry in the green plane at cell 3"), std::string::npos);
}

TEST(MitLookup, AzimuthsFollowTheTangentFrame) {
  const MitDims d{9, 9, 36, 36};  // 10 degree bins
  // L at theta 45, azimuth from -X: phi_in = 0 means L toward -X.
  const float s = std::sqrt(0.5f);
  auto c = mitCellOf(d, {-s, 0, s}, {0, 0, 1});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->thetaIn, 4);
  EXPECT_EQ(c->phiIn, 0);
  // L toward -Y: phi_in = 90 degrees (bin 9); V toward +X: phi_out = 180, phi_diff = 90 (bin 9).
  c = mitCellOf(d, {0, -s, s}, {s, 0, s});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->phiIn, 9);
  EXPECT_EQ(c->phiDiff, 9);
  EXPECT_EQ(c->thetaOut, 4);
  EXPECT_FALSE(mitCellOf(d, {0, 0.6f, -0.8f}, {0, 0, 1}));
  EXPECT_EQ(parseMitDims("45,45,180,90").phiDiff, 180);
  EXPECT_THROW(parseMitDims("45,45,180"), ToolError);
  EXPECT_THROW(parseMitDims("45,45,180,0"), ToolError);
}

// The fuzz harness's seam: the same checks for a smaller table, with messages in its dimensions.
TEST(MerlReader, ASmallShapeRunsTheSameChecks) {
  const MerlShape shape{2, 3, 4};
  std::string b(shape.fileBytes(), '\0');
  const std::int32_t dims[3] = {4, 3, 2};  // any order with the right product, as for the real table
  std::memcpy(b.data(), dims, 12);
  const double v = 3.0, missing = -1.0, nan = std::nan("");
  std::memcpy(b.data() + 12 + (1 * 24 + 5) * 8, &v, 8);        // green, cell 5
  std::memcpy(b.data() + 12 + (2 * 24 + 7) * 8, &missing, 8);  // blue, cell 7
  const MerlTable t = parseMerlBytes("s.binary", b, shape);
  ASSERT_EQ(t.rgb.size(), 24u * 3);
  EXPECT_FLOAT_EQ(t.rgb[5 * 3 + 1], static_cast<float>(3.0 * kMerlScale[1]));
  EXPECT_EQ(t.missing, 1u);
  const auto error = [&](const std::string& bytes) {
    try {
      parseMerlBytes("s.binary", bytes, shape);
    } catch (const ToolError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(b + "x").find("1 bytes after the table (expected 588 in all)"), std::string::npos);
  std::memcpy(b.data() + 12 + (0 * 24 + 23) * 8, &nan, 8);
  EXPECT_NE(error(b).find("NaN entry in the red plane at cell 23 (theta_h 1, theta_d 2, phi_d 3)"), std::string::npos)
      << error(b);
  const std::int32_t real[3] = {90, 90, 180};
  std::memcpy(b.data(), real, 12);
  EXPECT_NE(error(b).find("expected a product of 2 x 3 x 4 = 24"), std::string::npos) << error(b);
}

// A finite double beyond float's range would be an infinite f_r in the float table (a fuzz finding).
TEST(MerlReader, RejectsAnEntryBeyondFloatRange) {
  std::string b = onesFile();
  setRaw(b, 2, 17, 1e300);
  EXPECT_NE(errorOf(b).find(
                "entry 1e+300 in the blue plane at cell 17 (theta_h 0, theta_d 0, phi_d 17) is beyond float range"),
            std::string::npos)
      << errorOf(b);
  setRaw(b, 2, 17, 1e30);  // 1e30 / 1500 * 1.66 fits a float
  EXPECT_EQ(errorOf(b), "");
}
