#include <doctest/doctest.h>

#include <fstream>

#include "common/file_checksum.hpp"
#include "test_support.hpp"

using namespace starfish;

TEST_SUITE("test_script_check") {
  TEST_CASE("CRC-32: the published check value, and a file's bytes as they are") {
    // The check value of CRC-32/ISO-HDLC (zlib, PNG, Ethernet) in the CRC catalogue.
    CHECK(crc32Of("123456789") == 0xcbf43926u);
    CHECK(crc32Of("") == 0u);
    CHECK(crc32Of("The quick brown fox jumps over the lazy dog") == 0x414fa339u);
    const test::TempDir dir("crc");
    const std::string file = dir.file("script.xml");
    {
      std::ofstream out(file, std::ios::binary);
      out << "123456789";
    }
    Diagnostics d;
    CHECK(fileCrc32(file, d) == 0xcbf43926u);
    CHECK(!fileCrc32(dir.file("missing.xml"), d));
    CHECK(test::linesOf(d) == std::vector<std::string>{dir.file("missing.xml") + ":0: cannot open file"});
  }
}
