// A settled bed written and read back keeps every grain where it was, relative to the frame it
// was saved in, and may be saved into a folder that does not exist yet.
#include <catch2/catch.hpp>
#include <filesystem>

#include "io/settled_bed.hpp"

using namespace drumroll;
namespace fs = std::filesystem;

TEST_CASE("a settled bed is saved into a new folder and read back in another frame", "[io]") {
  const fs::path root = fs::temp_directory_path() / "settled_bed_test";
  fs::remove_all(root);
  const std::string path = (root / "new" / "folder" / "bed.h5").string();
  dem::Particles p;
  dem::SphereSpec s;
  s.radius = 1e-3, s.density = 1600, s.position = Vec3(0.01, -0.02, 0.03), s.velocity = Vec3(0.1, 0, 0);
  p.add_sphere(s);
  dem::WallPose saved;
  saved.origin = Vec3(1, 2, 3);
  io::write_settled_bed(path, p, saved);
  REQUIRE(fs::exists(path));
  dem::WallPose other;
  other.origin = Vec3(-1, 0, 0);
  const dem::Particles q = io::read_settled_bed(path, other);
  REQUIRE(q.size() == 1);
  // Relative to its frame: (0.01, -0.02, 0.03) - (1, 2, 3) + (-1, 0, 0).
  CHECK((q.state.x[0] - Vec3(0.01 - 2, -0.02 - 2, 0.03 - 3)).norm() < 1e-12);
  CHECK((q.state.v[0] - Vec3(0.1, 0, 0)).norm() < 1e-12);
  CHECK(q.props.mass[0] == Approx(p.props.mass[0]));
  fs::remove_all(root);
}
