// MDAT_STATE (mode 14), the standard CCL state (../shared/ccl/CCL.md): its packed last word, the
// round trip, and refusals naming the byte.
#include <doctest/doctest.h>

#include "ccl/state.hpp"

using namespace starfish::ccl;

TEST_SUITE("test_ccl_state") {
  TEST_CASE("the last word packs ground fault, oil and pitch; pitch at +-90 stays in its 6 bits") {
    State s;
    s.gfi = 50;     // trunc(50 x 31/100) = 15
    s.oil = 100;    // 31
    s.pitch = -20;  // round(-20 x 63/180) = -7
    Frame f = std::get<Frame>(encode(s));
    CHECK(getUnsigned(f, 30, 2) == (15u | 31u << 5 | (static_cast<std::uint32_t>(-7) & 0x3F) << 10));
    State back = std::get<State>(decodeState(f));
    CHECK(back.gfi == doctest::Approx(15 * 100.0 / 31));
    CHECK(back.oil == 100);
    CHECK(back.pitch == doctest::Approx(-7 * 180.0 / 63));
    s.pitch = 90;  // 31.5 rounds to 32, past the field's 31
    f = std::get<Frame>(encode(s));
    CHECK(((getUnsigned(f, 30, 2) >> 10) & 0x3F) == 31);
    s.pitch = -90;
    CHECK(std::get<State>(decodeState(std::get<Frame>(encode(s)))).pitch == -90);  // -32 steps, reported clamped
  }

  TEST_CASE("decode(encode(state)) within each field's resolution") {
    State s;
    s.latitude = -33.5;
    s.longitude = -70.25;
    s.fix_age = 1100;  // saturates at 255 x 4
    s.time = {6, 30, 23, 59, 56};
    s.heading = 123.4;
    s.depth = 250.3;
    s.mission_mode = 6;
    s.faults = 0x80000001;
    s.faults_2 = 3;
    s.mission_leg = 7;
    s.est_velocity = 1.2;
    s.objective_index = 9;
    s.watts = 47;
    s.lat_goal = 1.3171;
    s.lon_goal = 103.7482;
    s.battery_percent = 64;
    const State b = std::get<State>(decodeState(std::get<Frame>(encode(s))));
    CHECK(b.latitude == doctest::Approx(-33.5).epsilon(1e-6));
    CHECK(b.longitude == doctest::Approx(-70.25).epsilon(1e-6));
    CHECK(b.fix_age == 1020);
    CHECK(b.time == s.time);
    CHECK(std::abs(b.heading - 123.4) <= 0.71);
    CHECK(b.depth == doctest::Approx(250.5));  // 0.5 m steps past 200 m
    CHECK(b.mission_mode == 6);
    CHECK(b.faults == 0x80000001);
    CHECK(b.mission_leg == 7);
    CHECK(b.est_velocity == doctest::Approx(1.2));
    CHECK(b.watts == 44);
    CHECK(b.battery_percent == 64);
    CHECK(b.lon_goal == doctest::Approx(103.7482).epsilon(1e-6));
  }

  TEST_CASE("a latitude past 90, a battery past 100 % or a time that is no date is refused, naming the byte") {
    const Frame good = std::get<Frame>(encode(State{}));
    Frame f = good;
    f[29] = 120;
    CHECK(std::get<DecodeError>(decodeState(f)).str() == "byte 29 (battery_percent): 120 is past 100");
    f = good;
    putUnsigned(f, 8, 3, 0);
    CHECK(std::get<DecodeError>(decodeState(f)).str() == "byte 8 (time): not a time of day and date");
    f = good;
    putSigned(f, 23, 3, encodeLatLon(-100));
    CHECK(std::get<DecodeError>(decodeState(f)).offset == 23);
    State s;
    s.battery_percent = 101;
    CHECK(std::get<std::string>(encode(s)) == "battery_percent must be 0..100");
  }
}
