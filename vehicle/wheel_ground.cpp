#include "vehicle/wheel_ground.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "tyre/root_find.h"
#include "tyre/slip_kinematics.h"
#include "tyre/soil_fields.h"
#include "tyre/tyre_spec_fields.h"
#include "vehicle/tractor_spec.h"

namespace offroad::vehicle {

namespace {

// Below this transient slip distance from -1 the wheel is taken as locked and the model's
// locked-wheel branch is used: the deflection approaches -sigma_x exponentially in distance slid,
// and 1e-6 is reached after 14 relaxation lengths of sliding.
constexpr double kLockedSnap = 1e-6;

// A tabulated model's history correction is renewed when the operating point has moved by more
// than these since it was made (or the wheel by half a cell): the map gives the fast changes, the
// correction the slow ones of the history.
constexpr double kCorrectionSlip = 0.01;
constexpr double kCorrectionSlipAngle = 0.005;  // rad
constexpr double kCorrectionLoadShare = 0.02;

// For the mass that a wheel's static load stands for (damping rates only).
constexpr double kStandardGravity = 9.80665;

tyre::TyreForces forces_at(const tyre::TyreModel& m, double slip, double alpha, double load) {
  return m.evaluate(tyre::OperatingPoint{slip, alpha, load, 1.0});
}

bool finite(double x) { return std::isfinite(x); }

}  // namespace

double slip_stiffness_N(const tyre::TyreModel& m, double load, double at_slip) {
  constexpr double h = 1e-4;
  return (forces_at(m, at_slip + h, 0.0, load).fx_N.value_or(0.0) - forces_at(m, at_slip - h, 0.0, load).fx_N.value_or(0.0)) /
         (2.0 * h);
}

double free_rolling_radius_m(const tyre::ModelInfo& info, const tyre::TyreSpec& tyre, double load) {
  // The reference of the travel reduction (ASAE S296): free rolling on a hard surface. Dry
  // concrete's friction; the result does not depend on it (no force at free rolling).
  tyre::Soil hard;
  hard.name = "free-rolling reference";
  hard.is_hard = true;
  hard.friction_coefficient = 0.8;
  hard.shear_deformation_modulus_m = 1e-3;
  const std::unique_ptr<tyre::TyreModel> m = info.make(tyre, hard);
  if (!forces_at(*m, 0.0, 0.0, load).axle_torque_Nm) return tyre.unloaded_radius_m;  // lateral-only models
  auto torque = [&](double s) { return forces_at(*m, s, 0.0, load).axle_torque_Nm.value_or(0.0); };
  constexpr double kRange = 0.2;  // a carcass deflects far less than 20 % of its radius
  if (!(torque(-kRange) < 0.0 && torque(kRange) > 0.0)) return tyre.unloaded_radius_m;
  const tyre::RootResult r = tyre::bisect(torque, -kRange, kRange, 1e-9, 100);
  // R_e is the radius at which that motion has zero slip: s0 = 1 - R_e / R driving (eq. 4.8),
  // s0 = R / R_e - 1 braking (eq. 4.9), the inverse of tyre::slip_at_radius; a rigid strip model
  // gives s0 = 0, R_e = R.
  if (!r.converged) return tyre.unloaded_radius_m;
  return r.x >= 0.0 ? tyre.unloaded_radius_m * (1.0 - r.x) : tyre.unloaded_radius_m / (1.0 + r.x);
}

double cornering_stiffness_N_per_rad(const tyre::TyreModel& m, double load) {
  constexpr double h = 1e-4;
  return (forces_at(m, 0.0, h, load).fy_N.value_or(0.0) - forces_at(m, 0.0, -h, load).fy_N.value_or(0.0)) / (2.0 * h);
}

// ---------------------------------------------------------------------------------------------
namespace {

// The bytes of a map's inputs. Doubles go in by bit pattern: two keys are equal only when every
// input is bit-identical (0.0 and -0.0 differ, which costs at most a second build).
class KeyBytes {
 public:
  void add(double v) {
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    bytes_.append(b, sizeof v);
  }
  void add(long long v) {
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    bytes_.append(b, sizeof v);
  }
  void add(std::string_view text) {
    add(static_cast<long long>(text.size()));  // length first, so that "ab"+"c" differs from "a"+"bc"
    bytes_.append(text);
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// Every kept field of a list, in list order: numbers by bit pattern, text with its length.
template <class Spec>
void add_fields(KeyBytes& k, const tyre::SpecFields<Spec>& all, const Spec& spec) {
  for (const tyre::Field<Spec>& f : all.fields) {
    if (f.at.number != nullptr) k.add(f.at.number(spec));
    else if (f.at.text != nullptr) k.add(std::string_view(f.at.text(spec)));
  }
}

struct MapCacheEntry {
  std::mutex building;                   // held while the map is built; later askers wait on it
  std::shared_ptr<const TyreMap> map;    // null until built (and after a build that threw)
  std::uint64_t last_used = 0;           // guarded by the store's mutex
};

}  // namespace

struct TyreMapCache::Store {
  mutable std::mutex mutex;  // guards everything below; never held during a build
  std::map<std::string, std::shared_ptr<MapCacheEntry>> entries;
  std::uint64_t clock = 0;
  long builds = 0, hits = 0;
};

TyreMapCache::TyreMapCache() : store_(std::make_unique<Store>()) {}
TyreMapCache::~TyreMapCache() = default;

std::string tyre_map_key(std::string_view model, const tyre::TyreSpec& t, const tyre::Soil& s, const TyreMapGrid& g) {
#if defined(__GLIBCXX__) && defined(__x86_64__)
  // Tripwire: a field added to the grid must be added to the key below, or two different grids
  // would share a map (size of x86-64 with libstdc++). The tyre's and the soil's members are the
  // field lists' (their own tripwires are there).
  static_assert(sizeof(TyreMapGrid) == 32, "TyreMapGrid changed: add the new field to tyre_map_key");
#endif
  KeyBytes k;
  k.add(model);
  add_fields(k, tyre::kTyreSpecFields, t);
  add_fields(k, tyre::kSoilFields, s);
  for (long long v : {static_cast<long long>(g.slips), static_cast<long long>(g.slip_angles), static_cast<long long>(g.loads)})
    k.add(v);
  k.add(g.slip_angle_max_rad);
  k.add(g.load_max_N);
  return k.take();
}

std::shared_ptr<const TyreMap> TyreMapCache::get(const tyre::ModelInfo& model, const tyre::TyreSpec& tyre,
                                                 const tyre::Soil& soil, const TyreMapGrid& grid) {
  Store& cache = *store_;
  std::string key = tyre_map_key(model.name, tyre, soil, grid);
  std::shared_ptr<MapCacheEntry> entry;
  {
    std::lock_guard<std::mutex> lock(cache.mutex);
    auto it = cache.entries.find(key);
    if (it != cache.entries.end()) {
      ++cache.hits;
      entry = it->second;
    } else {
      entry = std::make_shared<MapCacheEntry>();
      cache.entries.emplace(std::move(key), entry);
      if (cache.entries.size() > kTyreMapCacheCapacity) {
        auto oldest = cache.entries.end();
        for (auto e = cache.entries.begin(); e != cache.entries.end(); ++e)
          if (e->second != entry && (oldest == cache.entries.end() || e->second->last_used < oldest->second->last_used))
            oldest = e;
        cache.entries.erase(oldest);
      }
    }
    entry->last_used = ++cache.clock;
  }
  std::lock_guard<std::mutex> building(entry->building);
  if (!entry->map) {
    const std::unique_ptr<tyre::TyreModel> direct = model.make(tyre, soil);
    entry->map = std::make_shared<const TyreMap>(*direct, grid);
    std::lock_guard<std::mutex> lock(cache.mutex);
    ++cache.builds;
  }
  return entry->map;
}

TyreMapCacheStats TyreMapCache::stats() const {
  const Store& cache = *store_;
  std::lock_guard<std::mutex> lock(cache.mutex);
  return {cache.builds, cache.hits, cache.entries.size()};
}

void TyreMapCache::clear() {
  Store& cache = *store_;
  std::lock_guard<std::mutex> lock(cache.mutex);
  cache.entries.clear();
  cache.builds = cache.hits = 0;
}

// ---------------------------------------------------------------------------------------------
VerticalLoadTable::VerticalLoadTable(const tyre::TyreModel& model, const tyre::Soil& soil, double b, double l,
                                     double k_t, double load_max, int nodes) {
  if (nodes < 3 || !(k_t > 0.0) || !(load_max > 0.0)) throw std::invalid_argument("VerticalLoadTable: bad arguments");
  load_.assign(1, 0.0);
  deflection_.assign(1, 0.0);
  sinkage_.assign(1, 0.0);
  for (int i = 1; i < nodes; ++i) {
    const double w = load_max * i / (nodes - 1.0);
    const tyre::TyreForces f = forces_at(model, 0.0, 0.0, w);
    // A load the model cannot carry (a spoke tyre bottoming out, or a solve that did not meet
    // the load) ends the table: beyond its last node the last segment continues (load_N).
    if (f.status != tyre::SolveStatus::ok) break;
    const double z = f.sinkage_m ? *f.sinkage_m : tyre::bekker_sinkage(soil, b, w / (b * l));
    if (!std::isfinite(z) || z < 0.0) throw std::runtime_error("VerticalLoadTable: model gives a bad sinkage");
    // The tyre's own deflection where the model has a carcass (the spoke models): one source of
    // truth for the tyre's vertical stiffness. Else the tyre file's k_t = rated_load / deflection.
    const double tyre_part = f.tyre_deflection_m ? *f.tyre_deflection_m : w / k_t;
    if (!std::isfinite(tyre_part) || tyre_part < 0.0)
      throw std::runtime_error("VerticalLoadTable: model gives a bad tyre deflection");
    const double d = tyre_part + z;
    if (!(d > deflection_.back())) break;
    load_.push_back(w);
    sinkage_.push_back(z);
    deflection_.push_back(d);
  }
  if (load_.size() < 3) throw std::runtime_error("VerticalLoadTable: the model carries too little of the load range");
}

double VerticalLoadTable::load_N(double d) const {
  if (d <= 0.0) return 0.0;
  const std::size_t n = deflection_.size();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(deflection_.begin(), deflection_.end(), d) - deflection_.begin());
  i = std::clamp<std::size_t>(i, 1, n - 1);  // beyond the table: the last segment continues
  const double f = (d - deflection_[i - 1]) / (deflection_[i] - deflection_[i - 1]);
  return load_[i - 1] + f * (load_[i] - load_[i - 1]);
}

double VerticalLoadTable::stiffness_N_per_m(double w) const {
  const double d = deflection_m(w), h = 1e-4 * std::max(d, 1e-3);
  return (load_N(d + h) - load_N(std::max(d - h, 0.0))) / (d + h - std::max(d - h, 0.0));
}

double VerticalLoadTable::deflection_m(double w) const {
  if (w <= 0.0) return 0.0;
  const std::size_t n = load_.size();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(load_.begin(), load_.end(), w) - load_.begin());
  i = std::clamp<std::size_t>(i, 1, n - 1);
  const double f = (w - load_[i - 1]) / (load_[i] - load_[i - 1]);
  return deflection_[i - 1] + f * (deflection_[i] - deflection_[i - 1]);
}

double VerticalLoadTable::sinkage_m(double w) const {
  if (w <= 0.0) return 0.0;
  const std::size_t n = load_.size();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(load_.begin(), load_.end(), w) - load_.begin());
  i = std::clamp<std::size_t>(i, 1, n - 1);
  const double f = (w - load_[i - 1]) / (load_[i] - load_[i - 1]);
  return sinkage_[i - 1] + f * (sinkage_[i] - sinkage_[i - 1]);
}

// ---------------------------------------------------------------------------------------------
ContactGeometry contact_geometry(const Eigen::Vector3d& c, const Eigen::Vector3d& axle, double radius,
                                 const sim::GroundPoint& ground) {
  ContactGeometry g;
  g.centre_world = c;
  g.soil = ground.soil;
  const Eigen::Vector3d& n = ground.normal_world;
  const Eigen::Vector3d a = axle.normalized();
  const Eigen::Vector3d w = n - n.dot(a) * a;  // the normal's part in the wheel plane
  const double w_norm = w.norm();
  const auto frame = sim::make_contact_frame(n, a);
  // Height of the centre above the ground plane through the query point (x, y, h).
  const Eigen::Vector3d on_ground(c.x(), c.y(), ground.height_m);
  const double centre_height = (c - on_ground).dot(n);
  // A wheel cambered beyond kMaxContactCamberRad against the ground (its disc within 10 deg of
  // lying flat: |n.a| = sin(camber), w_norm = cos(camber)) is out of contact: it would stand on its
  // sidewall, which no tyre model here describes, and the lowest point of a nearly flat disc, c - R
  // w/|w|, jumps around the rim with the slightest turn. Only an overturning tractor gets there;
  // its hull meets the ground soon after (Tractor::finish_step).
  if (!frame || !(w_norm > std::cos(kMaxContactCamberRad))) {
    g.penetration_m = -centre_height;
    return g;
  }
  const Eigen::Vector3d lowest = c - radius * w / w_norm;
  g.penetration_m = radius * w_norm - centre_height;  // how far the lowest point is below the ground
  g.point_world = lowest + g.penetration_m * n;        // moved along the normal onto the surface
  g.frame = *frame;
  g.in_contact = g.penetration_m > 0.0;
  return g;
}

// ---------------------------------------------------------------------------------------------
WheelGround::WheelGround(const WheelGroundParams& params, std::vector<WheelSoil> soils)
    : params_(params), soils_(std::move(soils)), transient_(params.transient) {
  if (soils_.empty()) throw std::invalid_argument("WheelGround: no soils");
  for (const WheelSoil& s : soils_)
    if (s.model == nullptr || s.soil == nullptr) throw std::invalid_argument("WheelGround: a soil has no model");
}

const WheelForces& WheelGround::evaluate(const ContactGeometry& g, const Eigen::Vector3d& v_contact_world, double omega,
                                         double time_s, double dt_s, sim::EventLog& log) {
  const WheelGroundParams& p = params_;
  geometry_ = g;
  forces_ = WheelForces{};
  motion_ = tyre::ContactMotion{0.0, 0.0, omega * p.rolling_radius_m};
  if (!g.in_contact) {
    if (was_in_contact_) log.record({sim::EventKind::wheel_lift_off, event_number(p.wheel), time_s, -g.penetration_m, "clearance"});
    was_in_contact_ = false;
    write_.has_last = false;
    reader_.reset();
    transient_.reset(0.0, 0.0);  // off the ground the tread springs back
    last_good_ = forces_;
    return forces_;
  }
  if (!was_in_contact_) {
    log.record({sim::EventKind::wheel_touch_down, event_number(p.wheel), time_s, g.penetration_m, "penetration"});
    was_in_contact_ = true;
  }
  assert(g.soil >= 0 && static_cast<std::size_t>(g.soil) < soils_.size());
  const WheelSoil& ws = soils_[static_cast<std::size_t>(g.soil)];

  const Eigen::Vector3d v = sim::world_to_tyre(g.frame, v_contact_world);
  motion_.forward_speed_mps = v.x();
  motion_.lateral_speed_mps = v.y();
  const double penetration_rate = -v.z();
  const double fz = std::max(0.0, ws.vertical.load_N(g.penetration_m) + p.vertical_damping_N_s_per_m * penetration_rate);

  const tyre::DeflectionRates rates = transient_.rates(motion_);
  double slip = transient_.model_slip(motion_);  // reported; the model is called in model_forces()
  if (slip < -1.0 + kLockedSnap) slip = -1.0;
  const double alpha = transient_.slip_angle_rad();

  double fx_model = 0.0, fy_model = 0.0, mz = 0.0, rr = 0.0, axle = 0.0, sinkage = 0.0, fx_shear = 0.0;
  const bool memory = state_ != nullptr && !ws.soil->is_hard;  // hard surfaces keep no state
  if (!memory) reader_.reset();
  const bool at_rest = std::abs(motion_.forward_speed_mps) < p.rolling_resistance_hold_speed_mps;
  const double direction = tyre::TransientSlip::direction(motion_);
  // A wheel at rest reads ahead in the direction it last rolled: behind it lies its own rut.
  if (!at_rest) last_direction_ = direction;
  const WheelTrack track{g.point_world.head<2>(), g.frame.x_world.head<2>().normalized(), p.contact_width_m,
                         p.unloaded_radius_m};
  if (memory) reader_.update(*state_, track, last_direction_);
  if (fz > 0.0) {
    const ModelForces m = model_forces(ws, transient_.slip(), alpha, fz, motion_);
    if (memory && !at_rest && m.status == tyre::SolveStatus::ok)
      rut_left_ = write_soil_history(*state_, track, direction, *ws.soil, m.sinkage, write_);
    fx_model = m.fx;
    fx_shear = m.fx_shear;
    rr = m.rolling_resistance;
    axle = m.axle_torque;
    fy_model = m.fy;
    mz = m.mz;
    sinkage = m.sinkage;
    if (m.status != tyre::SolveStatus::ok)
      log.record({sim::EventKind::solver_warning, event_number(p.wheel), time_s, static_cast<double>(m.status), "tyre model solve"});
  }
  // Numerical trouble: report where, when and what, and hold the last good forces for this step.
  const double checks[] = {fz, fx_model, fy_model, mz, rr, axle};
  static constexpr std::string_view kNames[] = {"Fz", "Fx", "Fy", "Mz", "rolling resistance", "axle torque"};
  for (int k = 0; k < 6; ++k) {
    if (!finite(checks[k])) {
      log.record({sim::EventKind::numerical_trouble, event_number(p.wheel), time_s, checks[k], kNames[k]});
      forces_ = last_good_;
      forces_.tyre_damping_Nms = std::max(forces_.tyre_damping_Nms, 0.0);
      return forces_;
    }
  }

  const double sigma_x = transient_.params().longitudinal_relaxation_length_m;
  const double sigma_y = transient_.params().lateral_relaxation_length_m;
  // Secant stiffness of the deflection springs, F/u and F/v, bounded by the initial slopes
  // C_s/sigma_x and C_alpha/sigma_y (the models' curves are concave, so the secant is the
  // larger of secant and tangent) and kept above 1 % of them so that a sliding tyre stays damped.
  const double u = transient_.deflection_x_m();
  const double v_defl = transient_.deflection_y_m();
  const double kx_lin = std::max(ws.slip_stiffness_N, 1.0) / sigma_x;
  const double ky_lin = std::max(ws.cornering_stiffness_N_per_rad, 1.0) / sigma_y;
  // The deflection spring carries the shear part of Fx (the net force less its compaction part).
  const double kx = std::abs(u) > 1e-9 * sigma_x ? std::clamp(fx_shear / u, 0.01 * kx_lin, kx_lin) : kx_lin;
  const double ky = std::abs(v_defl) > 1e-9 * sigma_y ? std::clamp(fy_model / v_defl, 0.01 * ky_lin, ky_lin) : ky_lin;
  const double rolling_speed = std::max(std::abs(motion_.tread_speed_mps), std::abs(motion_.forward_speed_mps));
  const double fade = p.deflection_damping_fade_speed_mps / (p.deflection_damping_fade_speed_mps + rolling_speed);
  const double load_share = std::min(1.0, fz / p.static_load_N);
  const double mass = p.static_load_N / kStandardGravity;
  const double scale = 2.0 * p.deflection_damping_ratio * fade * load_share;
  const double cx = scale * std::sqrt(kx * mass);
  const double cy = scale * std::sqrt(ky * mass);
  const double fx = fx_model + cx * rates.du_dt_mps;
  const double fy = fy_model + cy * rates.dv_dt_mps;

  // Implicit coupling: d(Fx)/d(omega) over the step. The deflection rate moves with omega R times
  // (1 - s') when the tread runs faster than the ground (V_r then moves with omega too), else R.
  const double k_secant = kx;
  double factor = 1.0;
  const double tread = motion_.tread_speed_mps;
  if (tread != 0.0 && std::abs(tread) >= std::abs(motion_.forward_speed_mps))
    factor = std::clamp(1.0 - (tread > 0.0 ? 1.0 : -1.0) * u / sigma_x, 0.0, 2.0);
  const double r = p.rolling_radius_m;

  forces_.force_tyre_frame = Eigen::Vector3d(fx, fy, fz);
  forces_.mz_Nm = mz;
  forces_.rolling_resistance_N = rr;
  // The ground's moment on the wheel: the model's steady-state one (turned to act on the wheel)
  // and the bristle damper's force at the tread radius.
  forces_.tyre_torque_Nm = -axle - r * (fx - fx_model);
  forces_.tyre_damping_Nms = r * r * factor * (k_secant * dt_s + cx);
  forces_.slip = slip;
  forces_.slip_angle_rad = alpha;
  forces_.forward_speed_mps = motion_.forward_speed_mps;
  forces_.sinkage_m = sinkage;
  last_good_ = forces_;
  return forces_;
}

// The model's forces at one operating point, turned to the world sense of the wheel's motion.
WheelGround::ModelForces WheelGround::model_forces(const WheelSoil& ws, double world_slip, double alpha, double fz,
                                                   const tyre::ContactMotion& motion) {
  const WheelGroundParams& p = params_;
  // The models are written for forward motion; a wheel running backwards sees them mirrored
  // (s, Fx, Mz and the axle torque turn sign). A model that is not odd in s (the spoke models:
  // their shear force is not zero at s = 0) then gives a force that jumps when U + omega R
  // changes sign, and a wheel at rest does that every few steps: the standstill spring has two rest positions, one per direction, and the tractor
  // rocks between them for ever (issue 9: +-35 N every output sample on the loam and on
  // concrete). So while the contact is nearly at rest (its mean speed (U + omega R)/2 and its
  // sideways speed both below the hold speed) the two readings are blended, weighted by
  // (1 +- |mean speed| / hold speed)/2: at rest the spring is the model's odd part in s, zero at
  // zero deflection, and the force is continuous through zero speed. A contact that moves faster
  // either way gets one evaluation, as before (so does a tyre sliding sideways: it is not at rest).
  const double dir = tyre::TransientSlip::direction(motion);
  const double speed = std::abs(motion.forward_speed_mps);
  const double rolling = std::min(speed / p.rolling_resistance_hold_speed_mps, 1.0);
  const double sign_u = motion.forward_speed_mps < 0.0 ? -1.0 : 1.0;
  const double mean_speed = 0.5 * (motion.forward_speed_mps + motion.tread_speed_mps);
  const double motion_speed = std::max(std::abs(mean_speed), std::abs(motion.lateral_speed_mps));
  const double w_dir = 0.5 * (1.0 + std::min(motion_speed / p.rolling_resistance_hold_speed_mps, 1.0));
  ModelForces out;
  for (int pass = 0; pass < 2; ++pass) {
    const double d = pass == 0 ? dir : -dir;
    const double w = pass == 0 ? w_dir : 1.0 - w_dir;
    if (w == 0.0) break;
    // The vehicle's slip is against the free-rolling radius, the model's against the unloaded one.
    double slip = tyre::slip_at_radius(d * world_slip, p.rolling_radius_m, p.unloaded_radius_m);
    if (slip < -1.0 + kLockedSnap) slip = -1.0;
    // On soil with a history the model itself reads it (a map cannot: the history is a function
    // along the track, not a few numbers); on fresh soil the map, if any, as without memory.
    const tyre::OperatingPoint op{slip, alpha, fz, speed};
    tyre::WarmStart* warm = d > 0.0 ? &warm_ : &warm_mirror_;
    const tyre::TyreForces f =
        reader_.profile().virgin ? ws.model->evaluate(op, warm) : forces_with_history(ws, op, d, warm);
    // The model's net Fx and axle torque as they are (tyre/tyre_model.h): the compaction
    // resistance is inside Fx and has no moment about the axle. It is a resistance to rolling,
    // so it fades out below the hold speed, where the wheel stands in its rut and only the tread's
    // deflection spring holds it (docs/models.md, "Force convention"). It is not mirrored with
    // the spring: in both readings it opposes the ground speed U (sign_u), so the blend does not
    // cancel it and it still stops a tractor rolling slowly in neutral.
    const double compaction = f.rolling_resistance_N.value_or(0.0);
    out.fx += w * d * (f.fx_N.value_or(0.0) + (1.0 - d * sign_u * rolling) * compaction);
    out.fx_shear += w * d * (f.fx_N.value_or(0.0) + compaction);
    out.rolling_resistance += w * rolling * compaction;  // the part of the compaction resistance in fx
    out.axle_torque += w * d * f.axle_torque_Nm.value_or(0.0);
    out.fy += w * f.fy_N.value_or(0.0);
    // Forces are applied at the point below the wheel centre; a model whose contact centre lies
    // ahead of it (the spoke models on soft soil) gives Mz about that centre, so the lateral
    // force's lever arm is added: M = Mz + x_c Fy.
    out.mz += w * d * (f.mz_Nm.value_or(0.0) + f.contact_offset_m.value_or(0.0) * f.fy_N.value_or(0.0));
    out.sinkage += w * (f.sinkage_m ? *f.sinkage_m : ws.vertical.sinkage_m(fz));
    if (f.status != tyre::SolveStatus::ok) out.status = f.status;
  }
  return out;
}

namespace {
// The quantities a history correction carries, as members of TyreForces.
constexpr std::optional<double> tyre::TyreForces::*kCorrected[] = {
    &tyre::TyreForces::fx_N, &tyre::TyreForces::fy_N, &tyre::TyreForces::mz_Nm, &tyre::TyreForces::rolling_resistance_N,
    &tyre::TyreForces::axle_torque_Nm, &tyre::TyreForces::sinkage_m, &tyre::TyreForces::contact_offset_m};
}  // namespace

tyre::TyreForces WheelGround::forces_with_history(const WheelSoil& ws, const tyre::OperatingPoint& op, double d,
                                                  tyre::WarmStart* warm) {
  tyre::SoilProfile& profile = reader_.profile();
  profile.direction = d;
  tyre::OperatingPoint with = op;
  with.history = &profile;
  if (ws.model == ws.direct) return ws.direct->evaluate(with, warm);
  // A tabulated model: the map at this step plus the history's effect, which the direct model
  // gives where it was last evaluated. The history changes over a cell's length of travel, so the
  // correction is renewed every half cell, and whenever the operating point has moved far enough
  // that the effect may differ (docs/models.md section 12: within 1 % of the direct model's peak
  // force, tests/scenarios/run/test_rear_in_front_rut.cpp).
  HistoryCorrection& c = correction_[d > 0.0 ? 0 : 1];
  const tyre::TyreForces mapped = ws.model->evaluate(op, nullptr);
  const Eigen::Vector2d here = geometry_.point_world.head<2>();
  const bool fresh = c.valid && c.soil == &ws && (here - c.at).norm() < 0.5 * state_->cell_size_m() &&
                     std::abs(op.slip - c.slip) < kCorrectionSlip && std::abs(op.slip_angle_rad - c.slip_angle_rad) < kCorrectionSlipAngle &&
                     std::abs(op.load_N - c.load_N) < kCorrectionLoadShare * c.load_N;
  if (fresh) {
    tyre::TyreForces out = mapped;
    for (std::size_t k = 0; k < std::size(kCorrected); ++k)
      if (out.*kCorrected[k]) out.*kCorrected[k] = *(out.*kCorrected[k]) + c.delta[k];
    return out;
  }
  const tyre::TyreForces direct = ws.direct->evaluate(with, warm);
  c.valid = direct.status == tyre::SolveStatus::ok;
  c.soil = &ws;
  c.at = here;
  c.slip = op.slip;
  c.slip_angle_rad = op.slip_angle_rad;
  c.load_N = op.load_N;
  for (std::size_t k = 0; k < std::size(kCorrected); ++k)
    c.delta[k] = (direct.*kCorrected[k]).value_or(0.0) - (mapped.*kCorrected[k]).value_or(0.0);
  return direct;
}

bool WheelGround::hold_at_rest(int soil, double load_N, double fx_N, double fy_N) {
  assert(soil >= 0 && static_cast<std::size_t>(soil) < soils_.size());
  const WheelSoil& ws = soils_[static_cast<std::size_t>(soil)];
  const double alpha_max = transient_.params().slip_angle_max_rad;
  const tyre::ContactMotion rest{};
  // At rest the forces are those of evaluate() with U = omega R = 0: the odd part in s of the
  // model's shear force, and its lateral force. Newton on (s, alpha) from the linear springs'
  // guess, with a forward-difference Jacobian (1e-6 in s and rad: the map's cells are >= 2.5e-3
  // wide and the models smooth at this scale). Converged when both forces are within 1e-6 of the load.
  const double tol = 1e-6 * std::max(load_N, 1.0);
  double s = std::clamp(fx_N / std::max(ws.slip_stiffness_N, 1.0), -0.5, 0.5);
  double a = std::clamp(fy_N / std::max(ws.cornering_stiffness_N_per_rad, 1.0), -0.5, 0.5);
  auto residual = [&](double s_, double a_) -> Eigen::Vector2d {
    const ModelForces m = model_forces(ws, s_, a_, load_N, rest);
    return {m.fx_shear - fx_N, m.fy - fy_N};
  };
  bool converged = false;
  constexpr int kMaxIterations = 30;
  for (int iter = 0; iter < kMaxIterations; ++iter) {
    const Eigen::Vector2d r = residual(s, a);
    if (r.cwiseAbs().maxCoeff() <= tol) {
      converged = true;
      break;
    }
    constexpr double h = 1e-6;
    Eigen::Matrix2d j;
    j.col(0) = (residual(s + h, a) - r) / h;
    j.col(1) = (residual(s, a + h) - r) / h;
    if (!(std::abs(j.determinant()) > 0.0)) break;
    const Eigen::Vector2d step = j.partialPivLu().solve(-r);
    // Damped to stay inside the tyre's range: a force beyond its grip has no solution and is
    // left at the clamp (the tractor then slides, as it should).
    s = std::clamp(s + std::clamp(step.x(), -0.1, 0.1), -0.99, 0.99);
    a = std::clamp(a + std::clamp(step.y(), -0.1, 0.1), -alpha_max, alpha_max);
  }
  transient_.reset(s, a);
  warm_ = warm_mirror_ = tyre::WarmStart{};
  return converged;
}

void WheelGround::advance(double omega_new, double dt_s) {
  if (!geometry_.in_contact) return;
  motion_.tread_speed_mps = omega_new * params_.rolling_radius_m;
  transient_.advance(motion_, dt_s);
}

WheelGroundParams wheel_ground_params(Wheel wheel, const tyre::TyreSpec& tyre, double rolling_radius_m,
                                      double static_load_N, const WheelSoil& home, double damping_ratio,
                                      const LowSpeedSpec& low_speed, double gravity_mps2) {
  WheelGroundParams p;
  p.wheel = wheel;
  p.unloaded_radius_m = tyre.unloaded_radius_m;
  p.contact_width_m = tyre.contact_width_m;
  p.rolling_radius_m = rolling_radius_m;
  p.static_load_N = static_load_N;
  const double k_vertical = home.vertical.stiffness_N_per_m(static_load_N);
  p.vertical_damping_N_s_per_m = 2.0 * damping_ratio * std::sqrt(k_vertical * (static_load_N / gravity_mps2));
  p.transient.longitudinal_relaxation_length_m = tyre.longitudinal_relaxation_length_m;
  p.transient.lateral_relaxation_length_m = tyre.relaxation_length_m;
  p.deflection_damping_ratio = low_speed.deflection_damping_ratio;
  p.deflection_damping_fade_speed_mps = low_speed.deflection_damping_fade_speed_mps;
  p.rolling_resistance_hold_speed_mps = low_speed.rolling_resistance_hold_speed_mps;
  return p;
}

std::vector<WheelSoil> wheel_soils(std::span<const std::unique_ptr<tyre::TyreModel>> direct,
                                   std::span<const std::shared_ptr<const TyreMap>> maps, const sim::Terrain& terrain,
                                   const tyre::TyreSpec& tyre, double static_load_N, double rolling_radius_m,
                                   sim::EventLog& events, int event_wheel) {
  // The carcass's vertical stiffness for the models that have none of their own (the strip
  // models; the spoke models' own deflection wins in the table): the tyre file's.
  const double k_tyre = tyre.rated_load_N / tyre.deflection_m;
  const double w_static = static_load_N;
  std::vector<WheelSoil> soils(direct.size());
  for (std::size_t k = 0; k < direct.size(); ++k) {
    WheelSoil& ws = soils[k];
    ws.model = maps[k] ? maps[k].get() : direct[k].get();
    ws.direct = direct[k].get();
    ws.soil = &terrain.soils()[k];
    ws.vertical = VerticalLoadTable(*direct[k], *ws.soil, tyre.contact_width_m, tyre.contact_length_m, k_tyre,
                                    6.0 * w_static);
    if (ws.vertical.carried_load_N() < 4.0 * w_static)
      events.record({sim::EventKind::solver_warning, event_wheel, 0.0, ws.vertical.carried_load_N(),
                     "tyre model carries less than 4 x the static load on this soil"});
    // dFx/ds in the vehicle's slip, at its zero: the model's slope at the free-rolling slip s0,
    // times ds_model/ds = R_e/R there.
    const double r_ratio = rolling_radius_m / tyre.unloaded_radius_m;
    ws.slip_stiffness_N = slip_stiffness_N(*direct[k], w_static, 1.0 - r_ratio) * r_ratio;
    ws.cornering_stiffness_N_per_rad = cornering_stiffness_N_per_rad(*direct[k], w_static);
  }
  return soils;
}

}  // namespace offroad::vehicle
