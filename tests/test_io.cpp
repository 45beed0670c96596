// The ground floor: JSON fields that name the file and field, atomic writes with the OS reason, the one number
// formatter.
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

using namespace evonav;
using evonav::testing::input_error;
namespace fs = std::filesystem;

TEST(Io, JsonFieldsNameFileFieldAndValue) {
  const auto j = nlohmann::json::parse(R"({"n": 12, "x": "a", "sub": {"k": 1.5}})");
  const io::JsonFields f(j, "f.json");
  EXPECT_EQ(f.integer("n", 0, 20), 12);
  EXPECT_EQ(input_error([&] { f.integer("n", 0, 10); }), "f.json: n: 12 is out of range, allowed [0, 10]");
  EXPECT_EQ(input_error([&] { f.number("x", 0, 1); }), "f.json: x: expected a number, got string");
  EXPECT_EQ(input_error([&] { f.require("y"); }), "f.json: y: missing field");
  EXPECT_EQ(input_error([&] { f.object("sub").number("k", 0, 1); }),
            "f.json: sub.k: 1.5 is out of range, allowed [0, 1]");
  EXPECT_EQ(input_error([&] { f.only({"n", "x"}); }), "f.json: sub: unknown field (allowed: n, x)");
}

TEST(Io, DeepJsonIsRefusedAtTheNestingLimit) {
  const auto nested = [](int depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  // 512 levels parse; 513 and 100,000 are refused with the limit named, without recursing.
  EXPECT_NO_THROW(io::parse_json(nested(io::kMaxJsonDepth), "d.json"));
  EXPECT_EQ(input_error([&] { io::parse_json(nested(io::kMaxJsonDepth + 1), "d.json"); }),
            "d.json: JSON nested deeper than 512 levels (evonav files need a handful)");
  EXPECT_EQ(input_error([&] { io::parse_json("{\"seed\": " + nested(100000) + "}", "d.json"); }),
            "d.json: JSON nested deeper than 512 levels (evonav files need a handful)");
  EXPECT_EQ(
      input_error([&] { io::parse_json("{\"a\": 1,, }", "m.json"); }).rfind("m.json: malformed JSON: parse error", 0),
      0u);
}

TEST(Io, MessagesShowAtMost80CharactersOfAValue) {
  nlohmann::json j;
  j["n"] = nlohmann::json::array();
  for (int i = 0; i < 1000; ++i) j["n"].push_back(i);
  const io::JsonFields f(j, "f.json");
  const auto m = input_error([&] { f.integer("n", 0, 10); });
  EXPECT_EQ(m, "f.json: n: expected an integer, got array " + j["n"].dump().substr(0, 80) + "...");
  EXPECT_EQ(io::preview(nlohmann::json(true)), "true");
}

TEST(Io, AtomicWriteReplacesWholeAndLeavesNoTemporary) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("io_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto file = (dir / "a.txt").string();
  io::write_file_atomic(file, "first");
  io::write_file_atomic(file, "second", io::Durability::no_fsync);
  EXPECT_EQ(io::read_text_file(file), "second");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);  // no temporary file left behind
  io::append_file(file, "+more");
  EXPECT_EQ(io::read_text_file(file), "second+more");
  // The OS reason is in the message.
  EXPECT_EQ(input_error([&] { io::write_file_atomic((dir / "missing" / "b.txt").string(), "x"); }),
            (dir / "missing" / "b.txt").string() + ": cannot write (No such file or directory)");
  EXPECT_EQ(input_error([&] { io::read_text_file((dir / "none").string()); }),
            (dir / "none").string() + ": cannot open file for reading (No such file or directory)");
  EXPECT_EQ(input_error([&] { io::read_json_file(dir.string()); }),
            dir.string() + ": is a folder, expected a JSON file");
  fs::remove_all(dir);
}

TEST(Io, NumbersAreTheShortestTextThatReadsBack) {
  EXPECT_EQ(io::number(0.1), "0.1");
  EXPECT_EQ(io::number(30.0), "30");
  EXPECT_EQ(io::number(-2.5e-7), "-2.5e-07");
  for (const double v : {1.0 / 3.0, 29.999999999999996, std::numeric_limits<double>::max(), 5e-324}) {
    EXPECT_EQ(std::strtod(io::number(v).c_str(), nullptr), v) << io::number(v);
  }
}

TEST(Io, OnlyRegularFilesOfBoundedSizeAreRead) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("io_read_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_EQ(input_error([] { io::read_text_file("/dev/zero"); }),
            "/dev/zero: is not a regular file (a device, pipe or socket); evonav reads regular files only");
  EXPECT_EQ(input_error([] { io::read_json_file(""); }), "(an empty path): cannot open it; give a file path");
  const auto big = (dir / "big.json").string();
  { std::ofstream(big) << "{}"; }
  fs::resize_file(big, io::kMaxInputBytes + 1);  // sparse: no disk used
  EXPECT_EQ(input_error([&] { io::read_json_file(big); }),
            big + ": is 67108865 bytes; evonav reads input files of at most 64 MiB");
  EXPECT_EQ(io::read_text_file(big, io::kAnySize).size(), io::kMaxInputBytes + 1);  // CSVs evonav wrote: any size
  const auto fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_EQ(input_error([&] { io::read_text_file(fifo); }),
            fifo + ": is not a regular file (a device, pipe or socket); evonav reads regular files only");
  fs::remove_all(dir);
}

TEST(Io, WritesNeverFollowALinkEvonavDidNotMake) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("io_links_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  const auto outside = (dir / "outside.txt").string();
  { std::ofstream(outside) << "precious\n"; }
  // An appended CSV planted as a link: refused, the target untouched.
  fs::create_symlink(outside, dir / "out" / "generations.csv");
  EXPECT_EQ(input_error([&] { io::append_file((dir / "out" / "generations.csv").string(), "row\n"); }),
            (dir / "out" / "generations.csv").string() +
                ": is a symbolic link; evonav writes its own files, not through links");
  // An atomic write replaces a link at its path by the file and leaves the link's target alone.
  io::write_file_atomic((dir / "out" / "generations.csv").string(), "new\n");
  EXPECT_FALSE(fs::is_symlink(dir / "out" / "generations.csv"));
  EXPECT_EQ(evonav::testing::slurp(outside), "precious\n");
  // A folder evonav makes, planted as a link; and the first link below a root.
  fs::create_directory_symlink(dir, dir / "out" / "tables");
  EXPECT_NE(input_error([&] { io::make_own_folder((dir / "out" / "tables").string()); }).find("is a symbolic link"),
            std::string::npos);
  EXPECT_EQ(io::first_link_below((dir / "out").string(), (dir / "out" / "tables" / "x").string()),
            (dir / "out" / "tables").string());
  EXPECT_EQ(io::first_link_below((dir / "out").string(), (dir / "out" / "none" / "x").string()), "");
  fs::remove_all(dir);
}

TEST(Io, DidYouMeanSuggestsTheNearestNameOfATypo) {
  const std::vector<std::string> names = {"population", "groups", "neurons", "eta_c", "eta_m", "seed"};
  EXPECT_EQ(io::did_you_mean("populaton", names), " (did you mean 'population'?)");   // a deletion
  EXPECT_EQ(io::did_you_mean("poplutaion", names), " (did you mean 'population'?)");  // two swaps
  EXPECT_EQ(io::did_you_mean("neuron", names), " (did you mean 'neurons'?)");
  EXPECT_EQ(io::did_you_mean("sede", names), " (did you mean 'seed'?)");  // a swap of neighbours
  EXPECT_EQ(io::did_you_mean("colour", names), "");                       // nothing near
  EXPECT_EQ(io::did_you_mean("x", {"y"}), "");  // a one-letter name is never a typo of another one-letter name
  EXPECT_EQ(io::did_you_mean("eta_x", names), " (did you mean 'eta_c'?)");  // a tie: the first
}
