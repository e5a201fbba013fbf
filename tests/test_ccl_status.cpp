// MDAT_STATUS_STARFISH (mode 48, ../shared/ccl/CCL.md): field by field at its bytes, the round trip
// within each field's resolution, and refusals naming the byte.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "ccl/status.hpp"

using namespace starfish::ccl;

namespace {
Status sample() {
  Status s;
  s.latitude = 1.3171;
  s.longitude = 103.7482;
  s.depth = 12.3;
  s.mode = Status::Mode::StationKeeping;
  s.bearing = 90;
  s.heading = 359.9;
  s.pitch = -12;
  s.roll = 200;  // clamped to 127
  s.altitude = 7.25;
  s.thruster = -45;
  s.speed = 1.5;
  s.battery = 87;
  s.leg = 3;
  s.temperature = 31;
  s.time = {12, 15, 10, 17, 40};
  s.faults = 0x400 | 0x200;
  s.mission = 1;
  s.last_command_id = 42;
  s.abort_mode = Status::Abort::NextPoint;
  s.sequence = 65535;
  return s;
}
}  // namespace

TEST_SUITE("test_ccl_status") {
  TEST_CASE("each field at its bytes, as the spec's table has them") {
    const Frame f = std::get<Frame>(encode(sample()));
    CHECK(f[0] == 0x30);
    CHECK(getSigned(f, 1, 3) == 61381);  // LATLON of 1.3171 (test_ccl_fields)
    CHECK((getUnsigned(f, 7, 2) & 0x1FFF) == 123);
    CHECK((getUnsigned(f, 7, 2) >> 13) == 2);  // station_keeping
    CHECK(f[9] == 64);
    CHECK(f[10] == 255);
    CHECK(getSigned(f, 11, 1) == -12);
    CHECK(getSigned(f, 12, 1) == 127);
    CHECK(getUnsigned(f, 13, 2) == 73);  // decimetres (7.25 m rounds to 7.3 m)
    CHECK(getSigned(f, 15, 1) == -45);
    CHECK(f[16] == 38);
    CHECK(f[17] == 87);
    CHECK(f[18] == 3);
    CHECK(getUnsigned(f, 23, 4) == 0x600);
    CHECK(f[27] == 1);
    CHECK(f[28] == 42);
    CHECK(f[29] == 2);
    CHECK(getUnsigned(f, 30, 2) == 65535);
  }

  TEST_CASE("decode(encode(status)) is the status within each field's resolution; no altitude and no leg survive") {
    Status s = sample();
    const Status back = std::get<Status>(decodeStatus(std::get<Frame>(encode(s))));
    CHECK(back.latitude == doctest::Approx(s.latitude).epsilon(1e-5));
    CHECK(back.longitude == doctest::Approx(s.longitude).epsilon(1e-6));
    CHECK(back.depth == doctest::Approx(12.3));
    CHECK(back.mode == Status::Mode::StationKeeping);
    CHECK(back.heading == 0);  // 359.9 is north
    CHECK(back.roll == 127);
    REQUIRE(back.altitude);
    CHECK(*back.altitude == doctest::Approx(7.3));
    CHECK(back.thruster == -45);
    CHECK(back.speed == doctest::Approx(1.52));
    CHECK(back.leg == 3);
    CHECK(back.time == s.time);
    CHECK(back.abort_mode == Status::Abort::NextPoint);
    CHECK(back.sequence == 65535);
    s.altitude.reset();
    s.leg.reset();
    const Status none = std::get<Status>(decodeStatus(std::get<Frame>(encode(s))));
    CHECK_FALSE(none.altitude);
    CHECK_FALSE(none.leg);
  }

  TEST_CASE("names of the vehicle and abort modes, both ways") {
    for (int i = 0; i < 8; ++i) CHECK(parseVehicleMode(nameOf(static_cast<Status::Mode>(i))) == static_cast<Status::Mode>(i));
    for (int i = 0; i < 5; ++i) CHECK(parseAbortMode(nameOf(static_cast<Status::Abort>(i))) == static_cast<Status::Abort>(i));
    CHECK(std::string(nameOf(Status::Mode::StationKeeping)) == "station_keeping");
    CHECK(std::string(nameOf(Status::Abort::NextPoint)) == "next_point");
    CHECK_FALSE(parseVehicleMode("sleeping"));
  }

  TEST_CASE("a field out of its range is refused, naming the byte; encoding refuses what cannot be sent") {
    const Frame good = std::get<Frame>(encode(sample()));
    Frame f = good;
    f[29] = 5;
    CHECK(std::get<DecodeError>(decodeStatus(f)).str() == "byte 29 (abort_mode): 5 is not an abort mode (0..4)");
    f = good;
    f[17] = 101;
    CHECK(std::get<DecodeError>(decodeStatus(f)).str() == "byte 17 (battery): 101 is past 100 percent");
    f = good;
    f[15] = 120;
    CHECK(std::get<DecodeError>(decodeStatus(f)).str() == "byte 15 (thruster): 120 is past 100 percent");
    f = good;
    putSigned(f, 1, 3, encodeLatLon(120));
    CHECK(std::get<DecodeError>(decodeStatus(f)).offset == 1);
    f = good;
    putUnsigned(f, 20, 3, 0);  // month 0
    CHECK(std::get<DecodeError>(decodeStatus(f)).str() == "byte 20 (time): not a time of day and date");
    Status s = sample();
    s.latitude = std::nan("");
    CHECK(std::get<std::string>(encode(s)) == "latitude must be -90..90 degrees");
    s = sample();
    s.thruster = 101;
    CHECK(std::get<std::string>(encode(s)) == "thruster must be -100..100 percent");
  }
}
