// MDAT_OBSTACLES_STARFISH (mode 50) and MDAT_TARGETS_STARFISH (mode 51), ../shared/ccl/CCL.md.
#include <doctest/doctest.h>

#include "ccl/reports.hpp"

using namespace starfish::ccl;

TEST_SUITE("test_ccl_reports") {
  TEST_CASE("obstacles: slots of 7 bytes, unused ones all 0xff, the radius saturating; round trip") {
    Obstacles r{{{150, 2, 15, 5.4}, {-300, -3, 0.8, 400}}, 513};
    const Frame f = std::get<Frame>(encode(r));
    CHECK(f[0] == 0x32);
    CHECK(f[1] == 2);
    CHECK(getSigned(f, 2, 2) == 150);
    CHECK(getUnsigned(f, 6, 2) == 150);  // DEPTH of 15 m
    CHECK(f[8] == 5);
    CHECK(f[15] == 255);                 // 400 m saturates
    for (int i = 16; i < 30; ++i) CHECK(f[static_cast<std::size_t>(i)] == 0xFF);
    CHECK(getUnsigned(f, 30, 2) == 513);
    const Obstacles back = std::get<Obstacles>(decodeObstacles(f));
    REQUIRE(back.obstacles.size() == 2);
    CHECK(back.obstacles[1].x == -300);
    CHECK(back.obstacles[1].top_depth == doctest::Approx(0.8));
    CHECK(back.obstacles[1].radius == 255);
    CHECK(back.sequence == 513);
  }

  TEST_CASE("targets: slots of 5 bytes, the newest detection's time, confidence in percent; round trip") {
    Targets r{{{200, 12, 88}, {300, -20, 80}}, {12, 15, 10, 2, 20}, 7};
    const Frame f = std::get<Frame>(encode(r));
    CHECK(f[0] == 0x33);
    CHECK(f[1] == 2);
    CHECK(f[6] == 88);
    for (int i = 12; i < 27; ++i) CHECK(f[static_cast<std::size_t>(i)] == 0xFF);
    const Targets back = std::get<Targets>(decodeTargets(f));
    REQUIRE(back.targets.size() == 2);
    CHECK(back.targets[1].y == -20);
    CHECK(back.targets[1].confidence == 80);
    CHECK(back.time == TimeDate{12, 15, 10, 2, 20});
    CHECK(back.sequence == 7);
  }

  TEST_CASE("a count past the slots, a used byte in an unused slot, a confidence past 100 % are refused, naming the byte") {
    Frame f = std::get<Frame>(encode(Obstacles{{{1, 2, 3, 4}}, 0}));
    f[1] = 5;
    CHECK(std::get<DecodeError>(decodeObstacles(f)).str() == "byte 1 (count): 5 obstacles; a frame holds 4");
    f[1] = 1;
    f[12] = 0;
    CHECK(std::get<DecodeError>(decodeObstacles(f)).str() == "byte 12 (slots): an unused slot must be all 0xff");
    Frame t = std::get<Frame>(encode(Targets{{{1, 2, 50}}, {}, 0}));
    t[6] = 150;
    CHECK(std::get<DecodeError>(decodeTargets(t)).str() == "byte 6 (confidence): 150 is past 100 percent");
    CHECK(std::get<std::string>(encode(Targets{{{1, 2, 101}}, {}, 0})) == "targets: x and y must be -32768..32767 m, confidence 0..100 percent");
    CHECK(std::get<std::string>(encode(Obstacles{std::vector<Obstacles::Obstacle>(5), 0})) == "obstacles: at most 4 a frame");
  }
}
