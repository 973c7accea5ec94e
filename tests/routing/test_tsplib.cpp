// The TSPLIB reader against TSPLIB itself: every optimal tour in ../shared/data/tsplib re-measures
// to its proven optimum exactly, and Christofides stays within 1.5 x of it on every instance (gaps
// recorded). Hand-computed distance rules, every EXPLICIT layout, and bad files that must name the
// file, the line and the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/error.hpp"
#include "io/tsplib.hpp"
#include "solvers/registries.hpp"
#include "solvers/routing/sequencer.hpp"
#include "tests/support/shared_data.hpp"

namespace omtscan {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> tsplib_instances() {
  std::vector<fs::path> out;
  const fs::path dir = test::shared_data_dir() / "tsplib";
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".tsp") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

RoutingProblem closed_problem(const TsplibInstance& inst) {
  RoutingProblem p;
  p.end_rule = EndRule::kClosed;
  p.distances = inst.distance_matrix();
  for (int i = 1; i < inst.dimension; ++i) p.tasks.push_back(i);
  return p;
}

TEST(TsplibData, OptimalToursReproduceTheProvenOptima) {
  OMTSCAN_REQUIRE_SHARED_DATA("tsplib");
  const auto optima = read_optima(test::shared_data_dir() / "tsplib" / "optima.txt");
  const auto instances = tsplib_instances();
  ASSERT_GE(instances.size(), 10u);
  int with_tour = 0;
  for (const fs::path& file : instances) {
    SCOPED_TRACE(file.string());
    const TsplibInstance inst = read_tsplib(file);
    EXPECT_EQ(inst.name, file.stem().string());
    ASSERT_EQ(static_cast<int>(inst.distance_matrix().size()), inst.dimension);
    const fs::path tour_file = fs::path(file).replace_extension(".opt.tour");
    ASSERT_TRUE(optima.count(inst.name)) << "no optimum listed for " << inst.name;
    if (!fs::exists(tour_file)) continue;
    ++with_tour;
    const std::vector<int> tour = read_tsplib_tour(tour_file, inst.dimension);
    EXPECT_EQ(tsplib_tour_length(inst, tour), optima.at(inst.name))
        << inst.name << " (" << inst.weight_type_name << ")";
  }
  EXPECT_GE(with_tour, 10);
}

TEST(TsplibData, ChristofidesWithinThreeHalvesOfTheOptimum) {
  OMTSCAN_REQUIRE_SHARED_DATA("tsplib");
  const auto optima = read_optima(test::shared_data_dir() / "tsplib" / "optima.txt");
  const auto plain = sequencer_registry().create("christofides");
  const auto polished = sequencer_registry().create(
      "christofides", {{"polish", std::vector<std::string>{"two_opt", "or_opt"}}});
  double gap_sum = 0.0, polished_gap_sum = 0.0;
  int count = 0;
  for (const fs::path& file : tsplib_instances()) {
    const TsplibInstance inst = read_tsplib(file);
    const RoutingProblem p = closed_problem(inst);
    const double opt = optima.at(inst.name);
    const RoutingResult a = plain->sequence(p);
    const RoutingResult b = polished->sequence(p);
    ASSERT_TRUE(a.summary.usable()) << a.summary.brief();
    ASSERT_TRUE(b.summary.usable()) << b.summary.brief();
    ASSERT_EQ(p.check_route(a.order), "");
    ASSERT_EQ(p.check_route(b.order), "");
    EXPECT_GE(a.length, opt) << inst.name;
    EXPECT_LE(a.length, 1.5 * opt) << inst.name;
    EXPECT_GE(b.length, opt) << inst.name;
    EXPECT_LE(b.length, a.length) << inst.name;
    const double gap = 100.0 * (a.length - opt) / opt,
                 gap_polished = 100.0 * (b.length - opt) / opt;
    RecordProperty(inst.name + "_gap_pct", std::to_string(gap));
    RecordProperty(inst.name + "_polished_gap_pct", std::to_string(gap_polished));
    std::printf("  %-10s n=%5d  christofides gap %6.2f%%  + 2-opt/or-opt %6.2f%%\n",
                inst.name.c_str(), inst.dimension, gap, gap_polished);
    gap_sum += gap;
    polished_gap_sum += gap_polished;
    ++count;
  }
  ASSERT_GT(count, 0);
  std::printf("  mean gap: christofides %.2f%%, polished %.2f%% over %d instances\n",
              gap_sum / count, polished_gap_sum / count, count);
}

TEST(TsplibDistances, HandComputedRules) {
  using T = TsplibWeightType;
  EXPECT_EQ(tsplib_distance(T::kEuc2d, {0, 0}, {3, 4}), 5.0);
  EXPECT_EQ(tsplib_distance(T::kEuc2d, {0, 0}, {1, 1}), 1.0);    // nint(1.414)
  EXPECT_EQ(tsplib_distance(T::kEuc2d, {0, 0}, {1.5, 0}), 2.0);  // nint(1.5) rounds up
  EXPECT_EQ(tsplib_distance(T::kCeil2d, {0, 0}, {1, 1}), 2.0);
  EXPECT_EQ(tsplib_distance(T::kMan2d, {0, 0}, {1.2, 2.4}), 4.0);  // nint(3.6)
  EXPECT_EQ(tsplib_distance(T::kMax2d, {0, 0}, {1.2, 2.4}), 2.0);  // max(nint 1.2, nint 2.4)
  // ATT: r = sqrt((dx^2 + dy^2) / 10), rounded, plus one if rounding went down.
  EXPECT_EQ(tsplib_distance(T::kAtt, {0, 0}, {10, 0}), 4.0);    // r = 3.162 -> 3 < r -> 4
  EXPECT_EQ(tsplib_distance(T::kAtt, {0, 0}, {30, 40}), 16.0);  // r = 15.81 -> 16
  EXPECT_EQ(tsplib_distance(T::kAtt, {0, 0}, {10, 30}), 10.0);  // r = 10 exactly
  // GEO: DDD.MM; one degree of longitude on the equator is 111.3 km -> floor(111.3 + 1).
  EXPECT_EQ(tsplib_distance(T::kGeo, {0, 0}, {0, 1.0}), 112.0);
  EXPECT_EQ(tsplib_distance(T::kGeo, {0, 0}, {0, 0.30}), 56.0);  // 30 minutes = half a degree
  // Degrees are truncated, not rounded: 0.55 is 55 minutes (0.9167 deg), 103 km, not 0.25 deg.
  EXPECT_EQ(tsplib_distance(T::kGeo, {0, 0}, {0.55, 0}), 103.0);
  EXPECT_EQ(tsplib_distance(T::kGeo, {-0.30, 0}, {0.30, 0}), 112.0);
}

std::string header(int n, const std::string& extra) {
  return "NAME: t\nTYPE: TSP\nDIMENSION: " + std::to_string(n) + "\nEDGE_WEIGHT_TYPE: EXPLICIT\n" +
         extra;
}

TEST(TsplibExplicit, EveryLayoutGivesTheSameMatrix) {
  // Symmetric 4 x 4: d(0,1)=1 d(0,2)=2 d(0,3)=3 d(1,2)=4 d(1,3)=5 d(2,3)=6.
  const std::map<std::string, std::string> layouts = {
      {"FULL_MATRIX", "0 1 2 3\n1 0 4 5\n2 4 0 6\n3 5 6 0\n"},
      {"UPPER_ROW", "1 2 3\n4 5\n6\n"},
      {"LOWER_ROW", "1\n2 4\n3 5 6\n"},
      {"UPPER_DIAG_ROW", "0 1 2 3\n0 4 5\n0 6\n0\n"},
      {"LOWER_DIAG_ROW", "0\n1 0\n2 4 0\n3 5 6 0\n"},
      {"UPPER_COL", "1\n2 4\n3 5 6\n"},
      {"LOWER_COL", "1 2 3 4 5 6\n"},  // line breaks are not significant
      {"UPPER_DIAG_COL", "0 1 0 2 4 0 3 5 6 0\n"},
      {"LOWER_DIAG_COL", "0 1 2 3 0 4 5 0 6 0\n"},
  };
  const double want[4][4] = {{0, 1, 2, 3}, {1, 0, 4, 5}, {2, 4, 0, 6}, {3, 5, 6, 0}};
  for (const auto& [format, body] : layouts) {
    SCOPED_TRACE(format);
    const TsplibInstance inst = parse_tsplib(
        header(4, "EDGE_WEIGHT_FORMAT: " + format + "\nEDGE_WEIGHT_SECTION\n" + body + "EOF\n"),
        "x.tsp");
    const DistanceMatrix d = inst.distance_matrix();
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) EXPECT_EQ(d(i, j), want[i][j]) << i << ", " << j;
    }
  }
}

TEST(TsplibParse, HeaderQuirksAndDisplayData) {
  // "KEY : value", "KEY: value" and "KEY value"; CRLF line ends; display coordinates for EXPLICIT.
  const std::string text =
      "NAME : quirky\r\nCOMMENT: a: b\r\nTYPE : TSP\r\nDIMENSION 3\r\nEDGE_WEIGHT_TYPE: "
      "EXPLICIT\r\n"
      "EDGE_WEIGHT_FORMAT : UPPER_ROW\r\nDISPLAY_DATA_TYPE: "
      "TWOD_DISPLAY\r\nEDGE_WEIGHT_SECTION\r\n 7 8\r\n 9\r\n"
      "DISPLAY_DATA_SECTION\r\n1 0 0\r\n2 1 0\r\n3 0 1\r\nEOF\r\n";
  const TsplibInstance inst = parse_tsplib(text, "quirky.tsp");
  EXPECT_EQ(inst.name, "quirky");
  EXPECT_EQ(inst.comment, "a: b");
  EXPECT_EQ(inst.dimension, 3);
  EXPECT_EQ(inst.distance(1, 2), 9.0);
  ASSERT_EQ(inst.coords.size(), 3u);
  EXPECT_EQ(inst.coords[2], (Point2{0, 1}));
}

// Expects parse to fail with an InputError at `line` whose message names the file and `what`.
template <class F>
void ExpectInputError(F&& parse, int line, const std::string& what,
                      const std::string& file = "bad.tsp") {
  try {
    parse();
    FAIL() << "expected InputError mentioning '" << what << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file);
    EXPECT_EQ(e.where().line, line) << e.what();
    const std::string msg = e.what();
    const std::string where = line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
    EXPECT_EQ(msg.rfind(where, 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(TsplibBadFiles, NameFileLineAndProblem) {
  const std::string coords3 = "NODE_COORD_SECTION\n1 0 0\n2 3 4\n3 6 8\nEOF\n";
  ExpectInputError(
      [&] { parse_tsplib("NAME: x\nEDGE_WEIGHT_TYPE: EUC_2D\n" + coords3, "bad.tsp"); }, 3,
      "missing DIMENSION");
  ExpectInputError([&] { parse_tsplib("NAME: x\nEDGE_WEIGHT_TYPE: EUC_2D\n", "bad.tsp"); }, 2,
                   "missing DIMENSION");
  ExpectInputError(
      [&] {
        parse_tsplib("NAME: x\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EUC_2D\n" + coords3, "bad.tsp");
      },
      8, "3 of DIMENSION 4");
  ExpectInputError(
      [&] {
        parse_tsplib(
            "NAME: x\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n",
            "bad.tsp");
      },
      6, "2 of DIMENSION 4");
  ExpectInputError(
      [&] {
        parse_tsplib("NAME: x\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_4D\n" + coords3, "bad.tsp");
      },
      3, "unknown EDGE_WEIGHT_TYPE 'EUC_4D'");
  ExpectInputError([&] { parse_tsplib("DIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\n", "bad.tsp"); }, 2,
                   "missing NODE_COORD_SECTION");
  ExpectInputError([&] { parse_tsplib("TYPE: ATSP\nDIMENSION: 3\n", "bad.tsp"); }, 1, "ATSP");
  ExpectInputError([&] { parse_tsplib("DIMENSION: -3\n", "bad.tsp"); }, 1, "positive integer");
  ExpectInputError(
      [&] {
        parse_tsplib(
            "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n1 2 2\n3 1 1\n",
            "bad.tsp");
      },
      5, "node 1 appears twice");
  ExpectInputError(
      [&] {
        parse_tsplib(
            "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n4 2 2\n3 1 1\n",
            "bad.tsp");
      },
      5, "node 4 outside 1..3");
  ExpectInputError(
      [&] {
        parse_tsplib("DIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 x 2\n",
                     "bad.tsp");
      },
      5, "not numbers");
  ExpectInputError(
      [&] {
        parse_tsplib("DIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 nan 2\n",
                     "bad.tsp");
      },
      5, "finite");
  ExpectInputError(
      [&] { parse_tsplib("DIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nFOO: 1\n", "bad.tsp"); }, 3,
      "unknown keyword 'FOO'");
  ExpectInputError(
      [&] {
        parse_tsplib(header(3, "EDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2\nEOF\n"),
                     "bad.tsp");
      },
      8, "2 of 3 weights before 'EOF'");
  ExpectInputError(
      [&] {
        parse_tsplib(header(2, "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n2 0\n"),
                     "bad.tsp");
      },
      8, "not symmetric: (2, 1) = 2 but (1, 2) = 1");
  ExpectInputError([&] { parse_tsplib(header(2, "EDGE_WEIGHT_FORMAT: WEIRD\n"), "bad.tsp"); }, 5,
                   "unknown EDGE_WEIGHT_FORMAT");
  ExpectInputError([&] { parse_tsplib(header(2, "EDGE_WEIGHT_SECTION\n1\n"), "bad.tsp"); }, 5,
                   "EDGE_WEIGHT_FORMAT");
}

TEST(TsplibBadFiles, ToursMustBePermutations) {
  const std::string head = "NAME: t.opt.tour\nTYPE: TOUR\nDIMENSION: 4\nTOUR_SECTION\n";
  EXPECT_EQ(parse_tsplib_tour(head + "1\n3\n2\n4\n-1\nEOF\n", "t.tour", 4),
            (std::vector<int>{0, 2, 1, 3}));
  EXPECT_EQ(parse_tsplib_tour(head + "1 3 2 4 -1\n", "t.tour"), (std::vector<int>{0, 2, 1, 3}));
  ExpectInputError([&] { parse_tsplib_tour(head + "1\n3\n3\n4\n-1\nEOF\n", "t.tour", 4); }, 7,
                   "node 3 appears twice (first on line 6)", "t.tour");
  ExpectInputError([&] { parse_tsplib_tour(head + "1\n2\n5\n4\n-1\n", "t.tour", 4); }, 7,
                   "tour node 5 outside 1..4", "t.tour");
  ExpectInputError([&] { parse_tsplib_tour(head + "1\n2\n3\n-1\nEOF\n", "t.tour", 4); }, 8,
                   "lists 3 of 4 nodes", "t.tour");
  ExpectInputError([&] { parse_tsplib_tour(head + "1\n2\n3\n4\n-1\n", "t.tour", 5); }, 3,
                   "does not match the instance's 5", "t.tour");
  ExpectInputError(
      [&] { parse_tsplib_tour("NAME: t\nTYPE: TOUR\nTOUR_SECTION\n1\n-1\n", "t.tour"); }, 3,
      "missing DIMENSION", "t.tour");
  ExpectInputError([&] { parse_tsplib_tour("TYPE: TSP\n", "t.tour"); }, 1, "not a tour", "t.tour");
  ExpectInputError([&] { parse_tsplib_tour("DIMENSION: 2\n", "t.tour"); }, 1,
                   "missing TOUR_SECTION", "t.tour");
}

TEST(TsplibBadFiles, ReadingNamesThePath) {
  const fs::path dir = fs::temp_directory_path() / "omtscan_test_tsplib";
  fs::create_directories(dir);
  const fs::path file = dir / "short.tsp";
  {
    std::ofstream out(file);
    out << "NAME: short\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 "
           "1\nEOF\n";
  }
  ExpectInputError([&] { read_tsplib(file); }, 7, "2 of DIMENSION 3", file.string());
  ExpectInputError([&] { read_tsplib(dir / "missing.tsp"); }, 0, "not found",
                   (dir / "missing.tsp").string());
  fs::remove_all(dir);
}

TEST(TsplibOptima, ParsesAndRejects) {
  const auto table =
      parse_optima("# proven optima\nberlin52 7542\n\natt48 10628  # ATT\n", "optima.txt");
  EXPECT_EQ(table.at("berlin52"), 7542.0);
  EXPECT_EQ(table.at("att48"), 10628.0);
  ExpectInputError([&] { parse_optima("a 1\nb\n", "optima.txt"); }, 2, "expected 'name value'",
                   "optima.txt");
  ExpectInputError([&] { parse_optima("a x\n", "optima.txt"); }, 1, "not a positive number",
                   "optima.txt");
  // A zero optimum would make every gap 0 % (issue 20).
  ExpectInputError([&] { parse_optima("a 1\nberlin52 0\n", "optima.txt"); }, 2,
                   "optimum '0' of berlin52 is not a positive number", "optima.txt");
}

TEST(TsplibTourOut, RoundTrips) {
  const std::vector<int> tour = {0, 3, 1, 2};
  EXPECT_EQ(parse_tsplib_tour(format_tsplib_tour("x", tour, "length 9"), "x.tour", 4), tour);
}

}  // namespace
}  // namespace omtscan
