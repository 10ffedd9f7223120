#include "io/scan_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "test_util.h"

namespace ringcal {

// Readable test names and ctest names for the encodings.
std::string EncodingName(PcdEncoding e) {
  switch (e) {
    case PcdEncoding::kAscii:
      return "ascii";
    case PcdEncoding::kBinary:
      return "binary";
    case PcdEncoding::kBinaryCompressed:
      return "binary_compressed";
  }
  return "unknown";
}

void PrintTo(PcdEncoding e, std::ostream* os) {
  *os << EncodingName(e);
}

namespace {

Scan SampleScan() {
  Scan s;
  s.has_intensity = s.has_layer = true;
  for (int i = 0; i < 50; ++i) {
    ScanPoint p;
    p.x = 5.0f + 0.01f * i;
    p.y = -1.5f + 0.123456f * i;
    p.z = 0.25f * static_cast<float>(i % 4);
    p.intensity = static_cast<float>(i);
    p.layer = i % 4;
    s.points.push_back(p);
  }
  return s;
}

void ExpectSame(const Scan& a, const Scan& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].x, b.points[i].x);
    EXPECT_EQ(a.points[i].y, b.points[i].y);
    EXPECT_EQ(a.points[i].z, b.points[i].z);
    EXPECT_EQ(a.points[i].intensity, b.points[i].intensity);
    EXPECT_EQ(a.points[i].layer, b.points[i].layer);
  }
}

class PcdRoundTrip : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(PcdRoundTrip, WriteThenReadGivesTheSamePoints) {
  test::TempDir dir;
  const Scan scan = SampleScan();
  ASSERT_TRUE(WriteScanPcd(scan, dir / "s.pcd", GetParam()).ok());
  auto back = ReadScan(dir / "s.pcd");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_TRUE(back->has_layer);
  EXPECT_TRUE(back->has_intensity);
  ExpectSame(scan, *back);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PcdRoundTrip,
                         ::testing::Values(PcdEncoding::kAscii, PcdEncoding::kBinary,
                                           PcdEncoding::kBinaryCompressed),
                         [](const ::testing::TestParamInfo<PcdEncoding>& param_info) {
                           return EncodingName(param_info.param);
                         });

std::string AsciiPcd(const std::string& layer_field) {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z " + layer_field +
         "\nSIZE 4 4 4 2\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 2 3 0\n4 5 6 1\nnan nan nan 2\n";
}

TEST(ScanIo, ReadsTheLayerUnderAnyOfItsNamesAndSkipsNaN) {
  for (const std::string& name : LayerFieldNames()) {
    test::TempDir dir;
    test::WriteText(dir / "s.pcd", AsciiPcd(name));
    auto s = ReadScan(dir / "s.pcd");
    ASSERT_TRUE(s.ok()) << name << ": " << s.message();
    EXPECT_TRUE(s->has_layer) << name;
    EXPECT_FALSE(s->has_intensity);
    ASSERT_EQ(s->points.size(), 2u);
    EXPECT_EQ(s->skipped_nan, 1u);
    EXPECT_EQ(s->points[1].layer, 1);
    EXPECT_FLOAT_EQ(s->points[1].z, 6.0f);
  }
}

TEST(ScanIo, WithoutALayerFieldLayersAreUnknown) {
  test::TempDir dir;
  test::WriteText(dir / "s.pcd", AsciiPcd("intensity"));
  auto s = ReadScan(dir / "s.pcd");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_FALSE(s->has_layer);
  EXPECT_TRUE(s->has_intensity);
  EXPECT_EQ(s->points[0].layer, -1);
}

TEST(ScanIo, ReadsKittiBin) {
  test::TempDir dir;
  const float v[] = {1, 2, 3, 0.5f, 4, 5, 6, 0.25f, NAN, NAN, NAN, 0};
  {
    std::ofstream out(dir / "s.bin", std::ios::binary);
    out.write(reinterpret_cast<const char*>(v), sizeof(v));
  }
  auto s = ReadScan(dir / "s.bin");
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(s->points.size(), 2u);
  EXPECT_EQ(s->skipped_nan, 1u);
  EXPECT_FLOAT_EQ(s->points[1].x, 4);
  EXPECT_FLOAT_EQ(s->points[1].intensity, 0.25f);
  EXPECT_FALSE(s->has_layer);
}

TEST(ScanIo, ReadsAsciiAndBinaryPly) {
  test::TempDir dir;
  test::WriteText(dir / "a.ply",
                  "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                  "property float z\nproperty float intensity\nproperty ushort ring\nend_header\n"
                  "1 2 3 10 0\n4 5 6 20 3\n");
  auto a = ReadScan(dir / "a.ply");
  ASSERT_TRUE(a.ok()) << a.message();
  ASSERT_EQ(a->points.size(), 2u);
  EXPECT_EQ(a->points[1].layer, 3);
  EXPECT_FLOAT_EQ(a->points[1].intensity, 20);

  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  const float v[] = {1, 2, 3, 7, 8, 9};
  bin.append(reinterpret_cast<const char*>(v), sizeof(v));
  test::WriteText(dir / "b.ply", bin);
  auto b = ReadScan(dir / "b.ply");
  ASSERT_TRUE(b.ok()) << b.message();
  ASSERT_EQ(b->points.size(), 2u);
  EXPECT_FLOAT_EQ(b->points[1].z, 9);
}

}  // namespace
}  // namespace ringcal
