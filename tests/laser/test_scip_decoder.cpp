// The SCIP 2.0 decoder against hand-made frames (values worked out by hand
// from the SCIP 2.0 specification's rules) and against every fault it must
// survive.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "coop/laser/scan.hpp"
#include "coop/laser/scip_decoder.hpp"
#include "coop/laser/scip_encoding.hpp"

namespace coop::laser {
namespace {

std::vector<ScipFrame> decodeAll(ScipDecoder& d, const std::string& bytes) {
  std::vector<ScipFrame> out;
  d.feed(bytes, out);
  return out;
}

// MD, steps 0..2, cluster 1, continuous; values 5432 ("1Dh"), 1234 ("0CB"),
// 23 ("00G"); data checksum: sum = 569, 569 & 63 = 57 -> 'i'. Time stamp 1000
// ms = "00?X", checksum 247 & 63 = 55 -> 'g'. "99" -> 'b'.
const std::string kHandMadeScan = "MD0000000201000\n99b\n00?Xg\n1Dh0CB00Gi\n\n";

// A UTM-30LX-EW's PP reply as the sensor sends it.
const std::string kUtm30lxPp =
    "PP\n00P\nMODL:UTM-30LX-EW;I\nDMIN:23;7\nDMAX:60000;J\nARES:1440;^\nAMIN:0;?\n"
    "AMAX:1080;Z\nAFRT:540;0\nSCAN:2400;U\n\n";

/// A full 1081-value MD frame built with the encoder.
std::string fullScan(std::uint32_t base, std::uint32_t ts) {
  std::string payload;
  for (std::uint32_t i = 0; i < 1081; ++i) payload += scip::encode(base + i, 3);
  std::string f = "MD0000108001000\n";
  scip::appendLine(f, "99");
  scip::appendLine(f, scip::encode(ts, 4));
  scip::appendDataBlock(f, payload);
  return f + "\n";
}

TEST(ScipEncoding, DecodesTheSpecificationExamples) {
  std::uint32_t v = 0;
  ASSERT_TRUE(scip::decode("CB", v));  // 2-character example: 1234
  EXPECT_EQ(v, 1234u);
  ASSERT_TRUE(scip::decode("1Dh", v));  // 3-character example: 5432
  EXPECT_EQ(v, 5432u);
  EXPECT_EQ(scip::encode(1234, 2), "CB");
  EXPECT_EQ(scip::encode(5432, 3), "1Dh");
}

TEST(ScipEncoding, RejectsCharactersOutsideTheEncoding) {
  std::uint32_t v = 7;
  EXPECT_FALSE(scip::decode("1/h", v));  // '/' = 0x2F < 0x30
  EXPECT_FALSE(scip::decode("1pA", v));  // 'p' = 0x70 > 0x6F
  EXPECT_FALSE(scip::decode("", v));
  EXPECT_EQ(v, 7u);
}

TEST(ScipEncoding, ChecksumsMatchTheSpecification) {
  EXPECT_EQ(scip::checksum("00"), 'P');
  EXPECT_EQ(scip::checksum("99"), 'b');
  EXPECT_TRUE(scip::lineChecksumOk("00P"));
  EXPECT_FALSE(scip::lineChecksumOk("00Q"));
}

TEST(ScipDecoder, DecodesAHandMadeScan) {
  ScipDecoder d;
  const auto frames = decodeAll(d, kHandMadeScan);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].kind, ScipFrame::Kind::kScan);
  const RawScan& s = frames[0].scan;
  EXPECT_EQ(s.command, "MD");
  EXPECT_EQ(s.start_step, 0);
  EXPECT_EQ(s.end_step, 2);
  EXPECT_EQ(s.cluster, 1);
  EXPECT_EQ(s.remaining, 0);
  EXPECT_EQ(s.timestamp_ms, 1000u);
  EXPECT_EQ(s.values, (std::vector<std::uint32_t>{5432, 1234, 23}));
}

TEST(ScipDecoder, ReadsTheSensorGeometryFromPp) {
  ScipDecoder d;
  const auto frames = decodeAll(d, kUtm30lxPp);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].kind, ScipFrame::Kind::kReply);
  EXPECT_EQ(frames[0].reply.command, "PP");
  EXPECT_EQ(frames[0].reply.status, "00");
  SensorParams p;
  ASSERT_TRUE(parseParams(frames[0].reply, p));
  EXPECT_EQ(p.model, "UTM-30LX-EW");
  EXPECT_EQ(p.dmin, 23u);
  EXPECT_EQ(p.dmax, 60000u);
  EXPECT_EQ(p.ares, 1440);
  EXPECT_EQ(p.amin, 0);
  EXPECT_EQ(p.amax, 1080);
  EXPECT_EQ(p.afrt, 540);
  EXPECT_EQ(p.scan_rpm, 2400);
  EXPECT_DOUBLE_EQ(p.scanPeriod(), 0.025);
  EXPECT_EQ(d.stats().checksum_errors, 0u);
}

TEST(ScipDecoder, ParamsNeedEveryField) {
  ScipReply r;
  r.status = "00";
  r.lines = {"DMIN:23", "DMAX:60000", "ARES:1440", "AMIN:0", "AMAX:1080", "AFRT:540"};
  SensorParams p;
  EXPECT_FALSE(parseParams(r, p));  // SCAN missing
  r.lines.push_back("SCAN:2400");
  EXPECT_TRUE(parseParams(r, p));
  r.status = "0E";
  EXPECT_FALSE(parseParams(r, p));
}

TEST(ScipDecoder, AnInfoLineWithABadChecksumDropsTheReply) {
  std::string pp = kUtm30lxPp;
  pp.replace(pp.find("DMIN:23;7"), 9, "DMIN:24;7");
  ScipDecoder d;
  EXPECT_TRUE(decodeAll(d, pp).empty());
  EXPECT_EQ(d.stats().checksum_errors, 1u);
}

TEST(ScipDecoder, DecodesVersionFields) {
  std::string vv = "VV\n00P\n";
  for (const char* l : {"VEND:Hokuyo Automatic Co.,Ltd.", "PROT:SCIP 2.0"}) {
    vv += std::string(l) + ";" + scip::checksum(l) + "\n";
  }
  ScipDecoder d;
  const auto frames = decodeAll(d, vv + "\n");
  ASSERT_EQ(frames.size(), 1u);
  const auto f = infoFields(frames[0].reply);
  EXPECT_EQ(f.at("PROT"), "SCIP 2.0");
  EXPECT_EQ(f.at("VEND"), "Hokuyo Automatic Co.,Ltd.");
}

TEST(ScipDecoder, AcknowledgementsAndErrorStatusAreReplies) {
  ScipDecoder d;
  // "50" (hardware trouble): 53 + 48 = 101, & 63 = 37 -> 'U'.
  const auto frames = decodeAll(d, "MD0000108001000\n00P\n\nBM\n02R\n\nMD0000108001000\n50U\n\n");
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].kind, ScipFrame::Kind::kReply);
  EXPECT_EQ(frames[0].reply.status, "00");
  EXPECT_EQ(frames[1].reply.command, "BM");
  EXPECT_EQ(frames[1].reply.status, "02");
  EXPECT_EQ(frames[2].reply.status, "50");
  EXPECT_EQ(d.stats().error_status, 2u);  // "02" and "50"
  EXPECT_EQ(d.stats().scans, 0u);
}

TEST(ScipDecoder, SplitsA1081BeamScanAcrossDataLines) {
  const std::string frame = fullScan(100, 123456);
  // 3243 characters: 50 lines of 64 + one of 43, each with a checksum.
  std::vector<std::size_t> lengths;
  for (std::size_t at = 0, nl; (nl = frame.find('\n', at)) != std::string::npos; at = nl + 1) {
    lengths.push_back(nl - at);
  }
  ASSERT_EQ(lengths.size(), 3u + 51u + 1u);  // echo, status, time, data, empty
  for (std::size_t i = 3; i < 53; ++i) EXPECT_EQ(lengths[i], 65u);
  EXPECT_EQ(lengths[53], 44u);
  EXPECT_EQ(lengths[54], 0u);
  ScipDecoder d;
  const auto frames = decodeAll(d, frame);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].scan.values.size(), 1081u);
  for (std::uint32_t i = 0; i < 1081; ++i) EXPECT_EQ(frames[0].scan.values[i], 100 + i);
  EXPECT_EQ(frames[0].scan.timestamp_ms, 123456u);
}

TEST(ScipDecoder, ByteByByteFeedingGivesTheSameFrames) {
  const std::string stream = kUtm30lxPp + fullScan(500, 1) + kHandMadeScan + fullScan(900, 2);
  ScipDecoder whole, bytes;
  const auto a = decodeAll(whole, stream);
  std::vector<ScipFrame> b;
  for (const char c : stream) bytes.feed(std::string_view(&c, 1), b);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].scan.values, b[i].scan.values);
}

TEST(ScipDecoder, ABadDataChecksumDropsTheScanAndTheNextOneDecodes) {
  std::string bad = fullScan(100, 1);
  const std::size_t line3 = bad.find('\n', bad.find('\n', bad.find('\n', 20) + 1) + 1);
  bad[line3 - 1] = bad[line3 - 1] == 'o' ? '0' : static_cast<char>(bad[line3 - 1] + 1);
  ScipDecoder d;
  const auto frames = decodeAll(d, bad + fullScan(200, 2));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].scan.values[0], 200u);
  EXPECT_EQ(d.stats().checksum_errors, 1u);
  EXPECT_EQ(d.stats().dropped_scans, 1u);
}

TEST(ScipDecoder, ABadStatusOrTimestampChecksumDropsTheScan) {
  std::string bad_status = kHandMadeScan;
  bad_status.replace(bad_status.find("99b"), 3, "99c");
  std::string bad_ts = kHandMadeScan;
  bad_ts.replace(bad_ts.find("00?Xg"), 5, "00?Yg");
  ScipDecoder d;
  EXPECT_TRUE(decodeAll(d, bad_status + bad_ts).empty());
  EXPECT_EQ(d.stats().checksum_errors, 2u);
  EXPECT_EQ(decodeAll(d, kHandMadeScan).size(), 1u);
}

TEST(ScipDecoder, ATruncatedFrameResynchronisesAtTheNextFrame) {
  const std::string a = fullScan(100, 1);
  for (const std::size_t cut : {std::size_t{5}, std::size_t{18}, std::size_t{25}, a.size() / 2,
                                a.size() - 2, a.size() - 1}) {
    ScipDecoder d;
    const auto frames = decodeAll(d, a.substr(0, cut) + fullScan(200, 2) + fullScan(300, 3));
    ASSERT_EQ(frames.size(), 2u) << "cut at " << cut;
    EXPECT_EQ(frames[0].scan.values[0], 200u) << "cut at " << cut;
    EXPECT_EQ(frames[1].scan.values[0], 300u);
  }
}

TEST(ScipDecoder, GarbageBeforeAFrameIsSkipped) {
  ScipDecoder d;
  const auto frames = decodeAll(
      d, std::string("\x01\xff garbage\r\nmore junk") + kHandMadeScan + "\n\n" + kUtm30lxPp);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].scan.values.size(), 3u);
  EXPECT_EQ(frames[1].reply.command, "PP");
}

TEST(ScipDecoder, GarbageLinesBeforeAReplyAreSkipped) {
  ScipDecoder d;
  const auto frames = decodeAll(d, "noise\nmore noise\n" + kUtm30lxPp);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].reply.command, "PP");
  EXPECT_GE(d.stats().resyncs, 1u);
}

TEST(ScipDecoder, AScip11ReplyDoesNotHideTheNextFrame) {
  // An old URG-04LX answers "SCIP2.0" in SCIP 1.1: a status without checksum.
  ScipDecoder d;
  const auto frames = decodeAll(d, "SCIP2.0\n0\n\n" + kUtm30lxPp);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].reply.command, "PP");
}

TEST(ScipDecoder, AnOverlongLineIsGarbage) {
  ScipDecoder d(128);
  const auto frames = decodeAll(d, std::string(5000, 'A') + "\n\n" + kHandMadeScan);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].kind, ScipFrame::Kind::kScan);
}

TEST(ScipDecoder, AWrongDataLengthIsNotAScan) {
  // Steps 0..3 announce 4 values but the block carries 3.
  ScipDecoder d;
  EXPECT_TRUE(decodeAll(d, "MD0000000301000\n99b\n00?Xg\n1Dh0CB00Gi\n\n").empty());
  EXPECT_EQ(d.stats().dropped_scans, 1u);
  EXPECT_EQ(decodeAll(d, kHandMadeScan).size(), 1u);
}

TEST(ScipDecoder, ResetForgetsAPartialFrame) {
  ScipDecoder d;
  const std::string a = fullScan(100, 1);
  EXPECT_TRUE(decodeAll(d, a.substr(0, a.size() / 2)).empty());
  d.reset();
  EXPECT_EQ(decodeAll(d, kHandMadeScan).size(), 1u);
  EXPECT_EQ(d.stats().dropped_scans, 1u);
}

TEST(ScipDecoder, ToleratesCrLf) {
  std::string crlf;
  for (const char c : kHandMadeScan) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  ScipDecoder d;
  EXPECT_EQ(decodeAll(d, crlf).size(), 1u);
}

TEST(Scan, ErrorCodesAndOutOfRangeValuesAreNotPoints) {
  RawScan raw;
  raw.start_step = 540;
  raw.values = {1, 22, 23, 1000, 60000, 60001, 65533};
  const Scan s = Scan::fromRaw(raw, SensorParams::utm30lx(), 0.0);
  ASSERT_EQ(s.size(), 7u);
  EXPECT_TRUE(std::isnan(s.ranges_m[0]));
  EXPECT_TRUE(std::isnan(s.ranges_m[1]));
  EXPECT_FLOAT_EQ(s.ranges_m[2], 0.023f);
  EXPECT_FLOAT_EQ(s.ranges_m[3], 1.0f);
  EXPECT_FLOAT_EQ(s.ranges_m[4], 60.0f);
  EXPECT_TRUE(std::isnan(s.ranges_m[5]));
  EXPECT_TRUE(std::isnan(s.ranges_m[6]));
  EXPECT_DOUBLE_EQ(s.angle(0), 0.0);  // step 540 = AFRT = front
  EXPECT_NEAR(s.angle(4), 4 * 2 * Scan::kPiD / 1440, 1e-12);
}

}  // namespace
}  // namespace coop::laser
