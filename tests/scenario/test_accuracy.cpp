// --accuracy: a request is parsed with its units and refused when malformed; the cheapest level
// whose worst seed meets every tolerance is chosen, and a request no level meets is refused
// saying what each level reaches.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/accuracy.hpp"
#include "scenario/input_error.hpp"

using namespace drumroll;
using Catch::Matchers::Contains;

namespace {

// Bands as validation/fidelity_bands.py writes them (values made up for the test).
std::string bands_file() {
  const std::string path = (std::filesystem::temp_directory_path() / "accuracy_bands.json").string();
  std::ofstream(path) << R"({"levels": {
    "publication": {"particle_steps": 9e12, "expected_error": {
        "distance": {"mean": 0, "worst": 0.5, "unit": "%"}, "stop_time": {"mean": 0, "worst": 4, "unit": "ms"},
        "tangential_share": {"mean": 0, "worst": 0.004, "unit": "absolute"}}},
    "draft": {"particle_steps": 1e10, "expected_error": {
        "distance": {"mean": 4, "worst": 6.0, "unit": "%"}, "stop_time": {"mean": 20, "worst": 35, "unit": "ms"},
        "tangential_share": {"mean": 0.02, "worst": null, "unit": "absolute"}}},
    "design": {"particle_steps": 2e12, "expected_error": {
        "distance": {"mean": 1, "worst": 1.8, "unit": "%"}, "stop_time": {"mean": 5, "worst": 12, "unit": "ms"},
        "tangential_share": {"mean": 0.003, "worst": 0.01, "unit": "absolute"}}}}})";
  return path;
}

}  // namespace

TEST_CASE("an accuracy request is read with its units", "[scenario]") {
  const auto r = parse_accuracy("distance=2%,stop_time=0.02s,tangential_share=0.01");
  REQUIRE(r.size() == 3);
  CHECK(r[0].quantity == "distance");
  CHECK(r[0].limit == 2.0);
  CHECK(r[1].limit == Approx(20.0));  // seconds to the bands' ms
  CHECK(r[2].limit == 0.01);
}

TEST_CASE("a malformed accuracy request is refused naming the part", "[scenario]") {
  const std::vector<std::pair<const char*, const char*>> bad = {
      {"distanc=2%", "unknown quantity"}, {"distance=-2%", "negative"}, {"distance=2", "takes %"},
      {"stop_time=20%", "takes ms or s"}, {"distance=two%", "not a number"}, {"distance", "expected quantity=tolerance"},
      {"", "expected quantity=tolerance"}, {"tangential_share=0.01%", "no unit"}};
  for (const auto& [spec, why] : bad) {
    INFO(spec);
    CHECK_THROWS_WITH(parse_accuracy(spec), Contains("--accuracy") && Contains(why));
  }
}

TEST_CASE("the cheapest level whose worst seed meets every tolerance is chosen", "[scenario]") {
  const std::string f = bands_file();
  CHECK(choose_level(parse_accuracy("distance=10%"), f).level == "draft");
  CHECK(choose_level(parse_accuracy("distance=2%"), f).level == "design");  // draft's worst seed: 6 %
  CHECK(choose_level(parse_accuracy("distance=2%,stop_time=5ms"), f).level == "publication");
  // A band not measured (null) never meets a request.
  CHECK(choose_level(parse_accuracy("tangential_share=0.5"), f).level == "design");
  const LevelChoice c = choose_level(parse_accuracy("distance=2%"), f);
  CHECK_THAT(c.why, Contains("design") && Contains("1.8") && Contains("draft") && Contains("6"));
}

TEST_CASE("a request no level meets, or without bands, is refused saying why", "[scenario]") {
  const std::string f = bands_file();
  CHECK_THROWS_WITH(choose_level(parse_accuracy("distance=0.1%"), f),
                    Contains("no level meets") && Contains("publication distance within 0.5"));
  CHECK_THROWS_WITH(choose_level(parse_accuracy("event_1=5ms"), f), Contains("no band for 'event_1'"));
  CHECK_THROWS_WITH(choose_level(parse_accuracy("distance=2%"), "/nonexistent/bands.json"),
                    Contains("no measured error bands") && Contains("fidelity_bands"));
}

TEST_CASE("a level's error band is read for the summary, or said to be not measured", "[scenario]") {
  const LevelBand b = level_band("design", bands_file());
  CHECK(b.measured);
  CHECK_THAT(b.text, Contains("distance 1.8 %") && Contains("stop_time 12 ms") && Contains("tangential_share 0.01"));
  CHECK_THAT(b.json, Contains("expected_error"));
  const LevelBand none = level_band("design", "/nonexistent/bands.json");
  CHECK_FALSE(none.measured);
  CHECK_THAT(none.text, Contains("not measured") && Contains("fidelity_bands"));
  CHECK_FALSE(level_band("ultra", bands_file()).measured);
}

TEST_CASE("bands are looked up per scene, and a scene without them says which scenes have them", "[scenario]") {
  const std::string f = bands_file_for("ramp_release_quick");
  CHECK_THAT(f, Contains("validation/report/fidelity_bands/ramp_release_quick/bands.json"));
  const LevelBand none = level_band("design", bands_file_for("no_such_scene"));
  CHECK_FALSE(none.measured);
  CHECK_THAT(none.text, Contains("not measured for this scene") && Contains("scenes with bands: "));
  CHECK_THROWS_WITH(choose_level(parse_accuracy("distance=2%"), bands_file_for("no_such_scene")),
                    Contains("no_such_scene/bands.json") && Contains("scenes with bands: "));
}

TEST_CASE("a level measured from one seed has no band to show and is never chosen", "[scenario]") {
  const std::string path = (std::filesystem::temp_directory_path() / "accuracy_one_seed.json").string();
  std::ofstream(path) << R"({"levels": {
    "publication": {"seeds": [1], "particle_steps": 9e12, "expected_error": {
        "distance": {"mean": null, "worst": null, "unit": "%"}}},
    "design": {"seeds": [1, 2], "particle_steps": 2e12, "expected_error": {
        "distance": {"mean": 1, "worst": 1.8, "unit": "%"}}}}})";
  const LevelBand b = level_band("publication", path);
  CHECK_THAT(b.text, Contains("none measured yet"));
  CHECK_THAT(level_band("design", path).text, Contains("distance 1.8 %") && !Contains("none measured"));
  CHECK(choose_level(parse_accuracy("distance=2%"), path).level == "design");
  CHECK_THROWS_WITH(choose_level(parse_accuracy("distance=1%"), path), Contains("publication distance not measured"));
}
