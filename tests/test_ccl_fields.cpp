// The standard CCL field encodings (../shared/ccl/CCL.md), checked against values worked out by
// hand from the spec's formulas at every band edge, and decode(encode(x)) within each field's
// resolution over the whole range.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "ccl/fields.hpp"

using namespace starfish::ccl;

TEST_SUITE("test_ccl_fields") {
  TEST_CASE("DEPTH at every band edge, negative and saturating") {
    struct Row {
      double depth;
      std::uint16_t raw;
      double decoded;
    };
    const Row rows[] = {{-1, 0, 0},         {0, 0, 0},           {12.34, 123, 12.3},   {99.95, 1000, 100},
                        {100, 1000, 100},   {199.9, 1500, 200},  {200, 1500, 200},     {999.5, 3099, 999.5},
                        {1000, 3100, 1000}, {5999.4, 8099, 5999}, {6000, 8100, 6000}, {11000, 8100, 6000}};
    for (const Row& r : rows) {
      CAPTURE(r.depth);
      CHECK(encodeDepth(r.depth) == r.raw);
      CHECK(decodeDepth(r.raw) == doctest::Approx(r.decoded));
    }
    CHECK(decodeDepth(0xE000 | 123) == doctest::Approx(12.3));  // the top 3 bits are another field's
    CHECK(decodeDepth(0x1FFF) == 6000);                          // past the last band
  }

  TEST_CASE("LATLON: the datum, negative latitude and longitude, both ends; raw as 24-bit two's complement") {
    struct Row {
      double degrees;
      std::int32_t raw;
    };
    const Row rows[] = {{1.3171, 61381}, {103.7482, 4835016}, {-33.5, -1561213}, {-70.25, -3273887},
                        {180, 8388607},  {-180, -8388607},    {90, 4194304},     {0, 0}};
    for (const Row& r : rows) {
      CAPTURE(r.degrees);
      CHECK(encodeLatLon(r.degrees) == r.raw);
      CHECK(std::abs(decodeLatLon(static_cast<std::uint32_t>(r.raw) & 0xFFFFFF) - r.degrees) <= 0.5 * 180 / 8388607.0);  // half a step
    }
    CHECK(std::abs(decodeLatLon(0xE82D83) + 33.5) <= 0.5 * 180 / 8388607.0);  // as the bytes carry it
    CHECK(encodeLatLon(200) == 8388607);                                    // saturates
  }

  TEST_CASE("HEADING: 359.9 is north again; negative and full turns wrap") {
    CHECK(encodeHeading(0) == 0);
    CHECK(encodeHeading(90) == 64);
    CHECK(encodeHeading(180) == 128);
    CHECK(encodeHeading(359.9) == 255);
    CHECK(decodeHeading(255) == 0);  // 360 means north
    CHECK(encodeHeading(-10) == 248);
    CHECK(encodeHeading(370) == encodeHeading(10));
    CHECK(decodeHeading(64) == doctest::Approx(90.353).epsilon(1e-4));
  }

  TEST_CASE("VELOCITY, TEMPERATURE and WATTS saturate at both ends") {
    CHECK(encodeVelocity(0) == 0);
    CHECK(encodeVelocity(1.5) == 38);
    CHECK(encodeVelocity(2.02) == 51);
    CHECK(encodeVelocity(11) == 255);
    CHECK(encodeVelocity(-1) == 0);
    CHECK(decodeVelocity(25) == 1.0);
    CHECK(encodeTemperature(-10) == 0);
    CHECK(encodeTemperature(0) == 26);
    CHECK(encodeTemperature(25.3) == 188);
    CHECK(encodeTemperature(36) == 255);
    CHECK(decodeTemperature(0) == -4);
    CHECK(encodeWatts(3.9) == 0);
    CHECK(encodeWatts(47) == 11);
    CHECK(encodeWatts(2000) == 255);
    CHECK(encodeWatts(-5) == 0);
    CHECK(decodeWatts(11) == 44);
  }

  TEST_CASE("TIME_DATE packs month, day, hour, minute and seconds/4 in 24 bits") {
    const TimeDate t{12, 15, 10, 17, 42};
    const std::uint32_t raw = encodeTimeDate(t);
    CHECK(raw == (42u / 4 | 17u << 4 | 10u << 10 | 15u << 15 | 12u << 20));
    CHECK(raw < (1u << 24));
    const TimeDate back = decodeTimeDate(raw);
    CHECK(back == TimeDate{12, 15, 10, 17, 40});  // seconds in steps of 4
    CHECK(decodeTimeDate(encodeTimeDate({13, 40, 30, 70, 99})) == TimeDate{12, 31, 23, 59, 56});  // clamped into range
  }

  TEST_CASE("decode(encode(x)) is x within each field's resolution, over the whole range") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> depth(0, 6000), latlon(-180, 180), heading(0, 360), speed(0, 10.2),
        temperature(-4, 35.8), watts(0, 1020);
    for (int i = 0; i < 20000; ++i) {
      const double d = depth(rng);
      const double resolution = d < 100 ? 0.1 : d < 200 ? 0.2 : d < 1000 ? 0.5 : 1.0;
      CHECK(std::abs(decodeDepth(encodeDepth(d)) - d) <= resolution / 2 + 1e-9);
      const double l = latlon(rng);
      CHECK(std::abs(decodeLatLon(static_cast<std::uint32_t>(encodeLatLon(l)) & 0xFFFFFF) - l) <= 0.5 * 180 / 8388607.0 + 1e-12);
      const double h = heading(rng), back = decodeHeading(encodeHeading(h));
      CHECK(std::abs(std::remainder(back - h, 360.0)) <= 0.5 * 360 / 255 + 1e-9);
      const double v = speed(rng);
      CHECK(std::abs(decodeVelocity(encodeVelocity(v)) - v) <= 0.02 + 1e-9);
      const double c = temperature(rng);
      CHECK(std::abs(decodeTemperature(encodeTemperature(c)) - c) <= 0.5 * 40 / 256 + 1e-9);
      const double w = watts(rng);
      CHECK(decodeWatts(encodeWatts(w)) <= w);  // WATTS truncates: never reports more than drawn
      CHECK(w - decodeWatts(encodeWatts(w)) < 4);
    }
  }
}
