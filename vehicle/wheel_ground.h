// The per-wheel coupling called every step:
//   ground query -> contact geometry (lowest point of the wheel disc, contact frame of
//   sim/contact_frame.h) -> contact velocity in the tyre frame -> vertical load from the
//   load-deflection table (tyre deflection plus the model's own sinkage) with damping ->
//   transient slip and slip angle (tyre/transient_slip.h; the seed's s and alpha in steady state)
//   -> tyre model (any of tyre/, per axle and soil, tabulated if slow) -> the model's net forces
//   and Mz at the contact point, its axle torque on the wheel's spin.
// A wheel off the ground carries nothing and its deflections spring back; a locked wheel
// (transient slip at -1) is given the model's locked-wheel limit.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "sim/contact_frame.h"
#include "sim/events.h"
#include "sim/soil_state.h"
#include "sim/terrain.h"
#include "tyre/model_registry.h"
#include "tyre/repetitive_loading.h"
#include "tyre/tyre_map.h"
#include "tyre/soil.h"
#include "tyre/transient_slip.h"
#include "tyre/tyre_model.h"
#include "tyre/tyre_spec.h"
#include "vehicle/soil_memory.h"
#include "vehicle/wheel.h"

namespace offroad::vehicle {

// The tyre map (tyre/tyre_map.h) is a tyre-layer type; the vehicle names it here.
using tyre::TyreMap;
using tyre::TyreMapGrid;

// The store's key of a map: the bytes of the model's name, every listed tyre and soil field
// (tyre/tyre_spec_fields.h, tyre/soil_fields.h; the names too) and the grid. Two inputs that differ
// in any of them have different keys.
std::string tyre_map_key(std::string_view model, const tyre::TyreSpec& tyre, const tyre::Soil& soil,
                         const TyreMapGrid& grid);

struct TyreMapCacheStats {
  long builds = 0;          // maps built since the last clear
  long hits = 0;            // requests answered by a map already built (or being built)
  std::size_t entries = 0;  // maps held now
};

// A store of built maps, owned by whoever runs tractors (a run owns one, a study one for all its
// cases, so that every case builds the same tractor on the same few soils from maps built once): a
// map costs thousands of model evaluations (about 0.1 s for extended, more for spoke) where the run
// itself may take less. A map is a pure function of the model, the tyre, the soil and the grid, so
// the key is all of them (tyre_map_key); a cached map is the very table a fresh
// build would give, and results do not change. Maps are immutable once built and shared between
// threads without locks in evaluate(); one built by a thread while others ask for the same key is
// built once, the others wait for it. The store keeps the kTyreMapCacheCapacity most recently used
// maps (about 0.45 MB each with the default grid); an evicted map lives on for as long as a tractor
// holds it.
inline constexpr std::size_t kTyreMapCacheCapacity = 64;
class TyreMapCache {
 public:
  TyreMapCache();
  ~TyreMapCache();
  TyreMapCache(const TyreMapCache&) = delete;
  TyreMapCache& operator=(const TyreMapCache&) = delete;

  std::shared_ptr<const TyreMap> get(const tyre::ModelInfo& model, const tyre::TyreSpec& tyre, const tyre::Soil& soil,
                                     const TyreMapGrid& grid);
  TyreMapCacheStats stats() const;
  void clear();  // drops the maps and zeroes the counts

 private:
  struct Store;
  std::unique_ptr<Store> store_;
};

// Vertical load against total deflection d (tyre deflection plus soil sinkage):
// d(W) = delta_t(W) + z(W), both from the tyre model at free rolling: z its sinkage (or Bekker's
// plate sinkage under W/(b l) if it gives none), delta_t its carcass deflection where it has a
// carcass (the spoke models), else W / k_t with k_t the tyre file's rated_load / deflection;
// tabulated over [0, load_max] and inverted. A load the model cannot carry ends the table early
// (carried_load_N() tells how far it got; the tractor reports a short table as an event).
class VerticalLoadTable {
 public:
  VerticalLoadTable() = default;
  VerticalLoadTable(const tyre::TyreModel& model, const tyre::Soil& soil, double contact_width_m,
                    double contact_length_m, double tyre_stiffness_N_per_m, double load_max_N, int nodes = 64);
  double load_N(double deflection_m) const;       // 0 for d <= 0
  double deflection_m(double load_N) const;       // the inverse
  double stiffness_N_per_m(double load_N) const;  // dW/dd there (tyre and soil in series)
  double sinkage_m(double load_N) const;          // z(W)
  double carried_load_N() const { return load_.empty() ? 0.0 : load_.back(); }  // the last node

 private:
  std::vector<double> load_, deflection_, sinkage_;
};

// What a wheel needs for one soil: the model (owned elsewhere) and tables derived from it.
struct WheelSoil {
  const tyre::TyreModel* model = nullptr;   // what the wheel calls on fresh soil: maybe a map
  const tyre::TyreModel* direct = nullptr;  // the model itself, called where the soil has a history
  const tyre::Soil* soil = nullptr;
  VerticalLoadTable vertical;
  double slip_stiffness_N = 0.0;        // C_s = dFx/ds at s = 0, static load
  double cornering_stiffness_N_per_rad = 0.0;  // C_alpha = dFy/dalpha at alpha = 0, static load
};

struct WheelGroundParams {
  Wheel wheel = Wheel::front_left;    // which wheel this is, for its events
  double unloaded_radius_m = 0.42;     // R of the tyre; > 0
  double contact_width_m = 0.204;      // b of the tyre: the width of soil it reads and leaves a rut in
  // Radius for the vehicle's slip (eq. 4.8 / 4.9) and the tread speed: the free-rolling radius on
  // a hard surface (free_rolling_radius_m). The models take slip against the unloaded radius and
  // are called with the same motion's slip converted (tyre::slip_at_radius).
  double rolling_radius_m = 0.42;
  double static_load_N = 5.2e3;        // for damping rates; > 0
  double vertical_damping_N_s_per_m = 0.0;
  tyre::TransientSlipParams transient;
  // Bristle damper of the deflections u and v: this fraction of critical damping for the wheel's
  // static mass on the deflection spring at its present (secant) stiffness F/u, so that the
  // standstill spring settles as fast on a soft soil, where it is soft, as on a hard surface.
  double deflection_damping_ratio = 1.0;
  double deflection_damping_fade_speed_mps = 0.5;
  double rolling_resistance_hold_speed_mps = 0.05;
};

struct ContactGeometry {
  bool in_contact = false;
  double penetration_m = 0.0;          // total deflection d (> 0 in contact); < 0 clearance
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();  // contact centre on the ground
  Eigen::Vector3d centre_world = Eigen::Vector3d::Zero();
  sim::ContactFrame frame;
  int soil = 0;
};

// The camber against the ground (the wheel plane's angle from the ground normal) beyond which a
// wheel is out of contact (80 deg): see contact_geometry.
inline constexpr double kMaxContactCamberRad = 1.3962634015954636;

// The lowest point of the wheel disc (centre c, spin axis a, radius R) against the ground plane
// at the query point: the disc's lowest point is c - R w/|w|, w = n - (n.a) a. Out of contact
// (penetration: minus the centre's height) when the camber exceeds kMaxContactCamberRad.
ContactGeometry contact_geometry(const Eigen::Vector3d& centre_world, const Eigen::Vector3d& axle_left_world,
                                 double radius_m, const sim::GroundPoint& ground);

struct WheelForces {
  Eigen::Vector3d force_tyre_frame = Eigen::Vector3d::Zero();  // Fx, Fy, Fz at the contact (world via the frame)
  double mz_Nm = 0.0;                  // about the ground normal
  double rolling_resistance_N = 0.0;   // compaction resistance inside Fx (> 0 opposes rolling); not applied again
  double tyre_torque_Nm = 0.0;         // moment of the ground forces on the wheel about its axle (-axle torque)
  double tyre_damping_Nms = 0.0;       // -d(tyre torque)/d(omega), for the implicit spin step
  double slip = 0.0;                   // s given to the model (forward convention)
  double slip_angle_rad = 0.0;         // alpha given to the model
  double forward_speed_mps = 0.0;      // U
  double sinkage_m = 0.0;
};

class WheelGround {
 public:
  // `soils` is indexed like the terrain's soils.
  WheelGround(const WheelGroundParams& params, std::vector<WheelSoil> soils);

  // Evaluates the forces at the start of a step. v_contact_world: velocity of the carrier body's
  // material point at the contact. Records events (lift-off, touch-down, trouble) into `log`.
  const WheelForces& evaluate(const ContactGeometry& g, const Eigen::Vector3d& v_contact_world, double omega_radps,
                              double time_s, double dt_s, sim::EventLog& log);
  // Advances the deflection states over the step with the new wheel speed.
  void advance(double omega_new_radps, double dt_s);

  // Sets the deflection states (e.g. to the steady state at the start of a run).
  void reset_transient(double slip, double slip_angle_rad) { transient_.reset(slip, slip_angle_rad); }
  // Sets the deflection states of a wheel standing still on `soil` under `load_N` so that its
  // tread spring pushes with fx_N and fy_N (tyre frame): the pre-load that holds a parked tractor
  // on a slope from t = 0. Returns false when the tyre cannot give these forces (the states are
  // then left at the nearest it reached).
  bool hold_at_rest(int soil, double load_N, double fx_N, double fy_N);

  // Terrain memory (sim/soil_state.h): with a state, the wheel reads the soil's history along its
  // track before calling the model (tyre/repetitive_loading.h, SoilProfile) and writes into the
  // cells it has rolled over the sinkage it left. nullptr: fresh soil everywhere, as without memory.
  void set_soil_state(sim::SoilState* state) { state_ = state; }
  // The history read at the last evaluation (virgin when there was none, or no memory).
  const tyre::SoilProfile& history() const { return reader_.profile(); }
  // The rut depth of the cell the wheel wrote last, once unloaded (NaN before its first write, and
  // without memory): the rut this wheel leaves behind it.
  double rut_left_m() const { return rut_left_; }

  const WheelForces& forces() const { return forces_; }
  const ContactGeometry& geometry() const { return geometry_; }
  const tyre::TransientSlip& transient() const { return transient_; }
  const WheelGroundParams& params() const { return params_; }
  const WheelSoil& soil(int i) const { return soils_[static_cast<std::size_t>(i)]; }
  bool in_contact() const { return geometry_.in_contact; }

 private:
  // The model's forces in the world sense of the wheel's motion (evaluate() and hold_at_rest()).
  struct ModelForces {
    double fx = 0.0, fx_shear = 0.0, rolling_resistance = 0.0, axle_torque = 0.0, fy = 0.0, mz = 0.0, sinkage = 0.0;
    tyre::SolveStatus status = tyre::SolveStatus::ok;
  };
  ModelForces model_forces(const WheelSoil& ws, double world_slip, double alpha, double fz, const tyre::ContactMotion& motion);
  // The model's answer on the history in profile_, read in direction d.
  tyre::TyreForces forces_with_history(const WheelSoil& ws, const tyre::OperatingPoint& op, double d, tyre::WarmStart* warm);

  WheelGroundParams params_;
  std::vector<WheelSoil> soils_;
  tyre::TransientSlip transient_;
  // Warm starts by the direction the model is read in: forward (d = +1) and mirrored (d = -1), so
  // that a direction change inside the at-rest blend keeps each start with its own solution.
  tyre::WarmStart warm_;
  tyre::WarmStart warm_mirror_;
  ContactGeometry geometry_;
  tyre::ContactMotion motion_;
  WheelForces forces_;
  WheelForces last_good_;
  bool was_in_contact_ = true;
  sim::SoilState* state_ = nullptr;
  SoilHistoryReader reader_;
  SoilWriteCursor write_;
  double rut_left_ = std::numeric_limits<double>::quiet_NaN();
  double last_direction_ = 1.0;  // of travel, the last time the wheel rolled
  // What the history changes in a tabulated model's answer, per direction (forward, mirrored):
  // direct minus map at the point it was taken (forces_with_history).
  struct HistoryCorrection {
    bool valid = false;
    const WheelSoil* soil = nullptr;
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    double slip = 0.0, slip_angle_rad = 0.0, load_N = 0.0;
    std::array<double, 7> delta{};  // fx, fy, mz, rolling resistance, axle torque, sinkage, contact offset
  };
  std::array<HistoryCorrection, 2> correction_{};
};

// C_s (at the model's slip at_slip) and C_alpha of a model at a load, by central differences of
// +-1e-4 (slip, rad): the models' curves are smooth there and the step is far above rounding.
double slip_stiffness_N(const tyre::TyreModel& m, double load_N, double at_slip = 0.0);
double cornering_stiffness_N_per_rad(const tyre::TyreModel& m, double load_N);

// A wheel's WheelSoil on each soil of the terrain, from its axle's models there (`direct[s]`, and
// `maps[s]` where tabulated, else null), at its static load and free-rolling radius: the vertical
// load table to 6 x the static load, and C_s and C_alpha. A soil that cannot carry 4 x the static
// load (the tyre map's range) is a solver warning of wheel `event_wheel` in `events`, with the load
// it stops at (beyond the table's end the last segment continues). Shared by the tractor's and the
// trailer's wheels.
std::vector<WheelSoil> wheel_soils(std::span<const std::unique_ptr<tyre::TyreModel>> direct,
                                   std::span<const std::shared_ptr<const TyreMap>> maps, const sim::Terrain& terrain,
                                   const tyre::TyreSpec& tyre, double static_load_N, double rolling_radius_m,
                                   sim::EventLog& events, int event_wheel);

struct LowSpeedSpec;  // vehicle/tractor_spec.h

// The parameters of a wheel on `tyre` at its start (the tractor's and the trailer's): its static
// load W and rolling radius; vertical damping at `damping_ratio` of critical for the mass W / g on
// the spring it stands on, `home`'s vertical stiffness at W (tyre and soil in series); the tyre's
// relaxation lengths; and the low-speed set of the tractor (one per run).
WheelGroundParams wheel_ground_params(Wheel wheel, const tyre::TyreSpec& tyre, double rolling_radius_m,
                                      double static_load_N, const WheelSoil& home, double damping_ratio,
                                      const LowSpeedSpec& low_speed, double gravity_mps2);

// The radius R_e = R (1 - s0) at which the model's tyre rolls freely (zero axle torque, s0 its
// slip there) on a hard surface at a load: R - delta/3 for a deflected spoke tyre, R for the
// rigid strip models and for a model without an axle torque. The vehicle measures slip against
// it, so that a free-rolling wheel on hard ground has zero slip, the reference of the travel
// reduction (docs/models.md section 11).
double free_rolling_radius_m(const tyre::ModelInfo& info, const tyre::TyreSpec& tyre, double load_N);

}  // namespace offroad::vehicle
