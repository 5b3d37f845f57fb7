#pragma once
// Scenario definitions: plain structs with defaults and units, filled from a TOML file and
// validated in one place (scenario.cpp). Every length is in metres, time in seconds, mass in kg.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dem/contact_params.hpp"
#include "dem/math.hpp"
#include "dem/shape.hpp"

namespace drumroll {

struct SimulationDef {
  std::optional<double> dt;      // explicit step [s]
  double dt_fraction = 0.05;     // step as a fraction of the critical step, when dt is not given
  double t_end = 0.1;            // [s]
  Vec3 gravity = Vec3(0, -9.81, 0);  // [m/s^2]
  double skin = 0.0;             // neighbour skin [m]; 0 = 0.4 x largest bounding radius
  // Touching super-quadric pairs: at most this many steps carried between exact solves (0: a
  // solve every step), while their surfaces move less than contact_carry_motion of the smaller
  // bounding radius (dem::CarryLimits).
  std::int64_t contact_carry_steps = 0;
  double contact_carry_motion = 1e-4;
  // A run stops as unstable when the energy balance error exceeds this fraction.
  double instability_threshold = 0.2;
};

struct ParticleDef {  // one explicit [[particle]]
  dem::ShapeKind shape = dem::ShapeKind::Sphere;
  double radius = 0;                  // sphere [m]
  Vec3 half_axes = Vec3::Zero();      // super-quadric (a, b, c) [m]
  double blockiness = 2;              // super-quadric n
  double density = 0;                 // [kg/m^3]
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

struct PopulationDef {  // a generated bed, [particles]
  bool present = false;
  dem::ShapeKind shape = dem::ShapeKind::Sphere;
  std::optional<std::int64_t> count;
  std::optional<double> fill;      // fraction of the container volume occupied by the bed
  double packing_fraction = 0.6;   // solid fraction assumed when converting fill to a count
  double radius_min = 0, radius_max = 0;  // spheres [m]
  // Super-quadrics: major axis length range, aspect ratios b/a and c/a, blockiness n.
  double major_axis_min = 0.8e-3, major_axis_max = 1.6e-3;  // [m]
  bool major_axis_is_full_length = true;  // true: the range is 2a; false: it is a
  double aspect_min = 0.8, aspect_max = 1.0;
  double blockiness_min = 2.5, blockiness_max = 5.0;
  // Draw the super-quadric population but make each grain a sphere of the same volume (the
  // shape knob of the speed-accuracy study: same sizes, same random stream).
  bool spheres_of_equal_volume = false;
  // Coarse-graining at equal fill mass: every size drawn is multiplied by this factor and a given
  // count divided by its cube (a fill fraction gives the fewer grains by itself). The contact
  // law is unchanged (the speed-accuracy study's "grains at the same fill mass").
  double coarse_grain = 1.0;
  double density = 1600;
  std::uint64_t seed = 1;
  std::optional<Vec3> region_min, region_max;  // fill box (default: inside the container)
  double settle_time = 0.5;        // maximum settling time [s]
  double settle_speed = 2e-3;      // settling ends once the rms grain speed is below this [m/s]
  std::string from;                // reuse a settled bed (HDF5) instead of generating one
  std::string save_settled;        // write the settled bed here (HDF5)
};

struct WallDef {  // one [[wall]]
  std::string type = "plane";  // plane | cylinder | mesh
  std::string name;
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitY();           // plane
  Vec3 origin = Vec3::Zero(), axis = Vec3::UnitZ();            // cylinder
  double radius = 0, length = 0;
  bool capped = true;
  std::string file;                                            // mesh (STL)
  double scale = 1.0;                                          // mesh coordinates x scale [m]
  Vec3 translate = Vec3::Zero();
  Vec3 velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();  // constant twist
};

struct OutputDef {
  std::string dir;             // default: out/<scenario name>
  double series_every = 1e-3;  // [s]
  double snapshot_every = 0;   // [s]; 0 = only the final state
  double progress_every = 2;   // wall-clock seconds between progress lines
  double checkpoint_every = 0; // [s] simulated; 0 = only on SIGINT/SIGTERM
  bool sphere_orientation = true;  // integrate the spheres' orientations (written, never used by the dynamics)
};

// ---- The rolling container (src/rigid, src/coupling) ----
struct RampDef {
  bool present = false;
  double angle_deg = 30;
  double length = 0.4;       // along the incline [m]
  double friction = 0.8;     // container-ramp Coulomb coefficient
  double restitution = 0.0;  // container-ramp (Bullet)
  double transition_radius = 0.0;  // arc tangent to ramp and floor [m]; 0 = a sharp corner
};

struct FloorDef {
  double length = 1.0;       // [m]
};

struct ContainerDef {
  bool present = false;
  double inner_radius = 0.0375, inner_length = 0.2;  // the DEM wall [m]
  double outer_radius = 0.04;  // rolls on the ramp [m]
  std::optional<double> mass, inertia;              // [kg], [kg m^2] about the axis
  std::optional<double> wall_thickness, density;    // or computed from these, with end caps
  // Resisting torque / normal force [m]. Default: a polymer tube on a hard floor, between
  // steel on steel (0.05 mm) and hard wood on hard wood (0.5 mm) (docs/scenario_reference.md).
  double rolling_resistance = 2e-4;
  std::optional<double> start_distance, start_height;  // release along the ramp from its foot [m]
  std::string mesh;            // a triangle mesh instead of the analytic cylinder (baffles)
  bool frozen_fill = false;    // grains glued to the container: a check, not a physics mode
};

struct MotionDef {
  std::string mode = "free";   // free | prescribed
  std::string kinematics;      // CSV t, vx, vy, omega for prescribed mode
  int substeps = 1;            // DEM steps per Bullet step and force exchange
};

struct StopDef {
  double speed = 5e-3;   // container speed below which it counts as stopped [m/s]
  double spin = 0.2;     // and spin [rad/s]
  double hold = 0.05;    // for this long [s]
  // Or: it rocks in place. A container whose fill has locked swings about a rest point, slowly
  // damped, without meeting the speed criterion; it counts as stopped once its position along
  // the floor has stayed within +-amplitude for `window` (0 = off).
  double amplitude = 0;  // [m]
  double window = 0.5;   // [s], longer than a rocking period
  bool end_run = false;  // end the run at the stop (after the hold)
};

// What the experiment itself measured, printed beside the run's own answer (no effect on it).
struct ReferenceDef {
  std::optional<double> stop_time;  // the experiment's container at rest [s]
  std::string source;               // who measured it
};

// simulation.fidelity (scenario/fidelity.hpp): a named set of the knobs that trade accuracy for
// speed, applied to the keys the scenario leaves unset.
struct FidelityDef {
  std::string level;  // "" when the scenario names none
  std::vector<std::pair<std::string, std::string>> applied;  // keys the level set, with its values
  std::vector<std::pair<std::string, std::string>> kept;     // keys it would set that the scenario sets, with theirs
  // The level's measured error band (scenario/accuracy.hpp, level_band): its JSON ("" when not
  // measured), one line for the closing report, and where it comes from.
  std::string band_json, band_text, band_source;
};

struct Scenario {
  std::string file;  // path as given
  std::string name;  // file stem
  SimulationDef simulation;
  dem::ContactLaw particle_law, wall_law;
  std::vector<ParticleDef> particles;
  PopulationDef population;
  std::vector<WallDef> walls;
  OutputDef output;
  RampDef ramp;
  FloorDef floor;
  ContainerDef container;
  MotionDef motion;
  StopDef stop;
  ReferenceDef reference;
  // Every key that decides the simulated state, flattened ("wall.0.radius") with its value as
  // written after --set: all keys except [output], [reference], simulation.t_end and stop.end_run,
  // which a resumed run may change. A checkpoint is only resumed under the same keys.
  std::vector<std::pair<std::string, std::string>> state_keys;
  // Keys that were given but have no effect in this scenario, each with its reason; `run` and
  // `check` print them and the summary keeps them.
  std::vector<std::string> warnings;
  // simulation.fidelity: the level and the knob values it set or left to the scenario.
  FidelityDef fidelity;
};

// Key=value overrides from the command line (`--set contact.friction=0.3`).
struct Override {
  std::string key, value;
};

// Reads and validates a scenario; throws InputError with file, key and value on bad input.
Scenario load_scenario(const std::string& file, const std::vector<Override>& overrides = {});
Scenario parse_scenario(const std::string& text, const std::string& file,
                        const std::vector<Override>& overrides = {});

}  // namespace drumroll
