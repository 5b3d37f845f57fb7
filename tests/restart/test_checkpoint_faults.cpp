// Checkpoints under faults: a write that fails anywhere (a dataset, the close) never replaces the
// previous checkpoint; a truncated, bit-flipped or edited checkpoint is refused as corrupt (exit
// code 2, naming the file); one of another build is refused naming both builds unless
// --accept-other-build, which warns.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "restart/build_id.hpp"
#include "restart/checkpoint_file.hpp"
#include "run/run.hpp"
#include "scenario/scenario.hpp"
#include "support/faults.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using namespace drumroll;

namespace {

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("drumroll_ckfault_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kStopScene = DRUMROLL_SOURCE_DIR "/scenarios/stop_regression.toml";
const std::vector<Override> kSets = {{"particles.count", "600"},          {"container.start_distance", "0.03"},
                                     {"container.rolling_resistance", "1e-3"}, {"stop.end_run", "false"},
                                     {"simulation.t_end", "0.05"},         {"output.checkpoint_every", "0.05"}};

RunResult run(const std::string& resume, bool accept_other_build = false) {
  RunOptions o;
  o.quiet = true, o.threads = 2, o.resume_dir = resume, o.accept_other_build = accept_other_build;
  return run_scenario(load_scenario(kStopScene, kSets), o);
}

// A finished run with its checkpoint, made once and copied for each check.
std::string checkpointed_run(const std::string& name) {
  static const std::string original = [] {
    const std::string d = fresh_dir("original");
    RunOptions o;
    o.quiet = true, o.threads = 2, o.out_dir = d;
    REQUIRE(run_scenario(load_scenario(kStopScene, kSets), o).status == RunStatus::Completed);
    return d;
  }();
  const std::string d = fresh_dir(name);
  fs::copy(original, d, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  return d;
}

test::ChildResult resume_cli(const std::string& dir, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"run", kStopScene, "--resume", dir, "--quiet", "--threads", "2"};
  for (const Override& o : kSets) args.insert(args.end(), {"--set", o.key + "=" + o.value});
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run_drumroll(args, dir + ".log");
}

// Flips the lowest bit of the first byte of a checkpoint entry's data, in the file.
void flip_byte(const std::string& path, const std::string& entry) {
  haddr_t offset = HADDR_UNDEF;
  {
    io::H5Handle f = io::open_file(path, false);
    io::H5Handle ds(H5Dopen2(f.get(), ("/reals/" + entry).c_str(), H5P_DEFAULT), H5Dclose);
    REQUIRE(ds.valid());
    offset = H5Dget_offset(ds.get());
  }
  REQUIRE(offset != HADDR_UNDEF);
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  file.seekg(static_cast<std::streamoff>(offset));
  char c = 0;
  file.read(&c, 1);
  c = static_cast<char>(c ^ 0x01);
  file.seekp(static_cast<std::streamoff>(offset));
  file.write(&c, 1);
}

restart::StateArchive archive(double base) {
  restart::StateArchive a;
  std::vector<double> big(60000);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = base + 1e-3 * static_cast<double>(i);
  a.put("world.particles.x", big);
  a.put("world.time", base);
  a.put_ints("neighbors.start", {1, 2, 3, static_cast<std::int64_t>(base)});
  return a;
}

restart::CheckpointHeader header(double t) {
  restart::CheckpointHeader h;
  h.drumroll_version = DRUMROLL_VERSION, h.build = build_identity(), h.scenario_file = "x.toml";
  h.scenario_keys = {{"contact.friction", "0.5"}}, h.time = t, h.steps = 7;
  return h;
}

}  // namespace

TEST_CASE("a checkpoint write that fails anywhere, its close included, leaves the previous checkpoint", "[restart]") {
  const std::string dir = fresh_dir("write_fails");
  const std::string path = restart::checkpoint_path(dir);
  restart::write_checkpoint(path, header(1.0), archive(1.0));
  const std::string good = slurp(path);
  const auto size = static_cast<rlim_t>(good.size());
  // Limits from "nothing can be written" to "all but the last byte": the last ones fail only
  // when HDF5 writes its metadata, in H5Fclose.
  bool close_failed = false;
  for (const rlim_t limit : {rlim_t{0}, rlim_t{2048}, size / 2, size - 4096, size - 512, size - 1}) {
    INFO("file size limit " << limit << " of " << size << " bytes");
    std::string message;
    {
      test::FileSizeLimit l(limit);
      try {
        restart::write_checkpoint(path, header(2.0), archive(2.0));
      } catch (const io::WriteError& e) {
        message = e.what();
      }
    }
    INFO(message);
    REQUIRE_THAT(message, Contains(path) && Contains("File too large") && Contains("left as it was"));
    close_failed = close_failed || message.find("close") != std::string::npos;
    CHECK(slurp(path) == good);
    CHECK_FALSE(fs::exists(path + ".tmp"));
    const restart::Checkpoint c = restart::read_checkpoint(path);
    CHECK(c.header.time == 1.0);
    CHECK(c.state.real_array("world.particles.x") == archive(1.0).real_array("world.particles.x"));
  }
  CHECK(close_failed);
  // Without a limit the new one replaces it.
  restart::write_checkpoint(path, header(2.0), archive(2.0));
  CHECK(restart::read_checkpoint(path).header.time == 2.0);
}

TEST_CASE("a truncated checkpoint is refused as corrupt, naming the file", "[restart]") {
  const std::string dir = checkpointed_run("truncated");
  const std::string path = restart::checkpoint_path(dir);
  const auto size = fs::file_size(path);
  const std::string whole = slurp(path);
  for (const std::uintmax_t keep : {size - 1, size / 2, std::uintmax_t{100}}) {
    INFO("kept " << keep << " of " << size << " bytes");
    std::ofstream(path, std::ios::binary | std::ios::trunc) << whole.substr(0, keep);
    REQUIRE(fs::file_size(path) == keep);
    REQUIRE_THROWS_WITH(run(dir), Contains(path) && Contains("corrupt"));
  }
  const test::ChildResult r = resume_cli(dir);
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains(path) && Contains("corrupt"));
  CHECK(test::count_lines(r.output) == 1);  // one message, no HDF5 error stack
}

TEST_CASE("a checkpoint with one flipped bit in the grain positions, or an edited header, is refused as corrupt", "[restart]") {
  SECTION("a bit of a grain position") {
    const std::string dir = checkpointed_run("flipped");
    const std::string path = restart::checkpoint_path(dir);
    flip_byte(path, "world.particles.x");
    REQUIRE_THROWS_WITH(run(dir), Contains(path) && Contains("corrupt") && Contains("world.particles.x"));
    const test::ChildResult r = resume_cli(dir);
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains(path) && Contains("corrupt") && Contains("world.particles.x"));
    CHECK_FALSE(fs::exists(dir + "/checkpoint.h5.tmp"));
  }
  SECTION("the header's simulated time") {
    const std::string dir = checkpointed_run("edited");
    const std::string path = restart::checkpoint_path(dir);
    {
      io::H5Handle f = io::open_file(path, true);
      io::H5Handle a(H5Aopen(f.get(), "time", H5P_DEFAULT), H5Aclose);
      const double t = 0.04;
      REQUIRE(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &t) >= 0);
    }
    REQUIRE_THROWS_WITH(run(dir), Contains(path) && Contains("corrupt") && Contains("header"));
    REQUIRE_THROWS_WITH(restart::read_checkpoint_header(path), Contains("corrupt"));
  }
}

TEST_CASE("a checkpoint of another build is refused naming both builds, and resumed with --accept-other-build", "[restart]") {
  const std::string dir = checkpointed_run("other_build");
  const std::string path = restart::checkpoint_path(dir);
  const std::string other = "rev 0123456789ab; GNU 99.1.0; -march=x86-64; flags -O2; bullet-float64 3.17; eigen 3.3.9";
  {
    restart::Checkpoint c = restart::read_checkpoint(path);
    CHECK(c.header.build == build_identity());  // a run records the build that wrote it
    c.header.build = other;
    restart::write_checkpoint(path, c.header, c.state);
  }
  REQUIRE_THROWS_WITH(run(dir), Contains(path) && Contains("another build") && Contains(other) &&
                                    Contains(build_identity()) && Contains("--accept-other-build"));
  const test::ChildResult refused = resume_cli(dir);
  INFO(refused.output);
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.output, Contains(other) && Contains(build_identity()));

  const test::ChildResult accepted = resume_cli(dir, {"--accept-other-build"});
  INFO(accepted.output);
  CHECK(accepted.exit_code == 0);
  CHECK_THAT(accepted.output, Contains("warning") && Contains(other) && Contains("may differ from an uninterrupted run"));
  // The checkpoint written at its end is of this build again.
  CHECK(restart::read_checkpoint_header(path).build == build_identity());
  CHECK(run(dir).status == RunStatus::Completed);
}

TEST_CASE("the build identity names the revision, compiler, target, flags and Bullet", "[restart]") {
  const std::string id = build_identity();
  for (const char* part : {"rev ", "GNU ", "-march=", "flags ", "-O3", "bullet-float64 "}) {
    INFO(part);
    CHECK_THAT(id, Contains(part));
  }
  CHECK_THAT(id, Contains(std::string("-march=") + build_target()));
  const test::ChildResult r = test::run_drumroll({"--version"}, fresh_dir("version") + "/out.txt");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Contains(build_identity()));
}

TEST_CASE("a format-1 checkpoint (before checksums and build identities) resumes only with --accept-other-build", "[restart]") {
  const std::string dir = checkpointed_run("format1");
  const std::string path = restart::checkpoint_path(dir);
  {  // what a format-1 checkpoint holds: no build, no checksums
    io::H5Handle f = io::open_file(path, true);
    for (const char* a : {"build", "checksum"}) REQUIRE(H5Adelete(f.get(), a) >= 0);
    for (const char* group : {"reals", "ints"}) {
      io::H5Handle g = io::open_group(f.get(), group);
      for (const std::string& k : io::member_names(g.get())) {
        io::H5Handle ds(H5Dopen2(g.get(), k.c_str(), H5P_DEFAULT), H5Dclose);
        REQUIRE(H5Adelete(ds.get(), "crc32") >= 0);
      }
    }
    io::H5Handle a(H5Aopen(f.get(), "format", H5P_DEFAULT), H5Aclose);
    const double one = 1;
    REQUIRE(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &one) >= 0);
  }
  REQUIRE_THROWS_WITH(run(dir), Contains(path) && Contains("another build") && Contains("format 1") &&
                                    Contains("--accept-other-build"));
  CHECK(run(dir, true).status == RunStatus::Completed);
  CHECK(restart::read_checkpoint_header(path).format == restart::kCheckpointFormat);
}
