#include "scenarios/run/run_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scenarios/run/tilt_table.h"

namespace offroad::scenarios {

using vehicle::Wheel;

namespace {

// The lowest forward gear whose speed at the engine's rated speed is at least 1.25 times `speed`.
int gear_for(const vehicle::Driveline& d, double rear_radius_m, double speed_mps) {
  const int gears = static_cast<int>(d.spec().forward_ratios.size());
  for (int g = 1; g <= gears; ++g) {
    const double top = d.spec().engine.rated_speed_radps / d.overall_ratio(g) * rear_radius_m;
    if (top >= 1.25 * speed_mps) return g;
  }
  return gears;
}

// The state after a step; the row-interval lateral acceleration is the loop's, kept as it was.
void measure(StepState& st, const Simulation& simulation, std::optional<PathFollower>& course_line) {
  const vehicle::Tractor& tractor = simulation.tractor();
  st.position = tractor.position();
  st.velocity = tractor.velocity();
  st.rotation = tractor.rotation();
  st.rear_axle_xy = rear_axle_xy(tractor);
  st.heading_rad = heading_rad(tractor);
  st.pitch_rad = -std::asin(std::clamp(st.rotation(2, 0), -1.0, 1.0));
  st.roll_rad = std::atan2(st.rotation(2, 1), st.rotation(2, 2));
  st.yaw_rate_radps = tractor.yaw_rate_radps();
  st.forward_mps = st.velocity.dot(st.rotation.col(0));
  st.lateral_mps = st.velocity.dot(st.rotation.col(1));
  st.speed_over_ground_mps = st.velocity.norm();
  // The fall line is the part of the ground normal normal to gravity: the normal leans downhill.
  // With gravity along -z that is (n_x, n_y, 0) exactly; on a tilt table, the platform's downhill.
  const Eigen::Vector3d n = simulation.terrain().query(st.position.x(), st.position.y()).normal_world;
  const Eigen::Vector3d down = simulation.gravity().normalized();
  const Eigen::Vector3d lean = n - n.dot(down) * down;
  st.downhill_mps = lean.norm() > 1e-9 ? st.velocity.dot(lean.normalized()) : 0.0;
  st.steer_rad = tractor.steer_angle_rad();
  st.rear_slip = 0.5 * (tractor.wheel(Wheel::rear_left).forces().slip + tractor.wheel(Wheel::rear_right).forces().slip);
  st.rear_rim_speed_mps = 0.5 * simulation.compiled().rear_tyre.unloaded_radius_m *
                          (tractor.wheel_speed_radps(Wheel::rear_left) + tractor.wheel_speed_radps(Wheel::rear_right));
  for (Wheel w : vehicle::all_wheels) {
    st.in_contact[w] = tractor.wheel(w).in_contact();
    st.wheel_load_N[w] = st.in_contact[w] ? tractor.wheel(w).forces().force_tyre_frame.z() : 0.0;
  }
  st.memory = simulation.soil_state() != nullptr;
  for (Wheel w : vehicle::all_wheels) {
    st.rut_left_m[w] = tractor.wheel(w).rut_left_m();
    st.rolling_resistance_N[w] = tractor.wheel(w).in_contact() ? tractor.wheel(w).forces().rolling_resistance_N : 0.0;
  }
  if (const vehicle::Trailer* trailer = simulation.trailer()) {
    st.trailer = trailer;
    const Eigen::Vector3d f = trailer->hitch_force_world();
    Eigen::Vector3d along(st.rotation(0, 0), st.rotation(1, 0), 0.0);
    if (along.squaredNorm() > 1e-12) along.normalize();
    const Eigen::Vector3d across(-along.y(), along.x(), 0.0);
    st.hitch_pull_N = f.dot(along);
    st.hitch_lateral_N = f.dot(across);
    st.hitch_vertical_N = f.z();
    st.articulation_rad = trailer->articulation_angle_rad();
    const Eigen::Vector3d a = trailer->axle_centre_world();
    st.trailer_axle_xy = Eigen::Vector2d(a.x(), a.y());
  }
  st.has_course = course_line.has_value();
  st.path_deviation_m = 0.0;
  if (course_line) {
    course_line->track(st.rear_axle_xy);
    st.path_deviation_m = course_line->cross_track_error(st.rear_axle_xy);
  }
}

}  // namespace

Eigen::Vector2d rear_axle_xy(const vehicle::Tractor& tractor) {
  const Eigen::Vector3d c = 0.5 * (tractor.wheel(Wheel::rear_left).geometry().centre_world +
                                   tractor.wheel(Wheel::rear_right).geometry().centre_world);
  return {c.x(), c.y()};
}

double highest_target_speed_mps(const Scenario& s) {
  double highest = s.initial.speed_mps;
  for (const Keyframe& k : s.speed_driver.target_mps.keys()) highest = std::max(highest, k.value);
  return highest;
}

double heading_rad(const vehicle::Tractor& tractor) {
  const Eigen::Vector3d x = tractor.rotation().col(0);
  return std::atan2(x.y(), x.x());
}

Simulation::Simulation(const CompiledScenario& compiled, vehicle::TyreMapCache* maps)
    : compiled_(compiled),
      terrain_(compiled.terrain()),
      world_([&] {
        sim::WorldParams wp;
        wp.step_s = compiled.scenario.time_step_s;
        return wp;
      }()),
      g_mps2_(world_.gravity().norm()),
      tractor_(world_, terrain_, compiled.tractor, compiled.front_tyre, compiled.rear_tyre,
               vehicle::Placement{compiled.scenario.initial.x_m, compiled.scenario.initial.y_m,
                                  compiled.scenario.initial.heading_rad, compiled.scenario.initial.speed_mps},
               maps, compiled.equipment()) {
  const auto& soils = compiled.soils;
  const bool soft = std::any_of(soils.begin(), soils.end(), [](const tyre::Soil& s) { return !s.is_hard; });
  if (compiled.scenario.terrain.memory && soft) {
    soil_state_ = std::make_unique<sim::SoilState>(compiled.scenario.terrain.cell_size_m);
    tractor_.set_soil_state(soil_state_.get());
  }
  if (compiled.has_trailer()) {
    trailer_ = std::make_unique<vehicle::Trailer>(world_, terrain_, compiled.trailer, compiled.trailer_tyre, tractor_, maps);
    trailer_->set_soil_state(soil_state_.get());
  }
}

bool Simulation::step(const vehicle::TractorControls& controls, double trailer_brake) {
  if (!trailer_) return tractor_.step(controls);
  if (tractor_.stopped() || trailer_->stopped()) return false;
  tractor_.apply_forces(controls);
  trailer_->apply_forces(trailer_brake);
  world_.step();
  const bool tractor_running = tractor_.finish_step();
  const bool trailer_running = trailer_->finish_step();
  return tractor_running && trailer_running;
}

double Simulation::tilt_platform(double time_s) {
  if (compiled_.scenario.terrain.shape != TerrainSpec::Shape::tilt_table) return 0.0;
  const double angle = platform_angle_rad(compiled_.scenario.terrain, time_s);
  world_.set_gravity(platform_gravity(compiled_.scenario.terrain, angle, g_mps2_));
  return angle;
}

ScenarioControls::ScenarioControls(const CompiledScenario& compiled, vehicle::Tractor& tractor)
    : s_(compiled.scenario),
      tractor_(tractor),
      speed_({1.0, s_.speed_driver.proportional_per_mps, s_.speed_driver.integral_per_m, 0.0}),
      drawbar_(s_.drawbar) {
  if (s_.path_driver.enabled)
    follower_.emplace(s_.path_driver.waypoints,
                      PathFollowerParams{s_.path_driver.preview_m, compiled.tractor.wheelbase_m,
                                         compiled.tractor.steering.max_angle_rad,
                                         s_.path_driver.stanley ? PathLaw::stanley : PathLaw::pure_pursuit,
                                         s_.path_driver.stanley_gain});
  default_gear_ = gear_for(tractor.driveline(), compiled.rear_tyre.unloaded_radius_m,
                           std::max(highest_target_speed_mps(s_), 1.0));
  tractor_.set_drawbar(drawbar_);
}

const vehicle::TractorControls& ScenarioControls::at(double time, double dt) {
  const InputTimelines& in = s_.inputs;
  vehicle::TractorControls& c = controls_;
  c.steer_rad = follower_ ? follower_->steer(rear_axle_xy(tractor_), heading_rad(tractor_), tractor_.forward_speed_mps())
                          : in.steer_rad.at(time);
  c.drive.throttle = s_.speed_driver.enabled
                         ? speed_.update(s_.speed_driver.target_mps.at(time), tractor_.forward_speed_mps(), dt)
                         : in.throttle.at(time);
  c.drive.gear = in.gear.empty() ? default_gear_ : static_cast<int>(std::lround(in.gear.at(time)));
  c.drive.brake_left = in.brake_left.at(time);
  c.drive.brake_right = in.brake_right.at(time);
  c.drive.service_brake = in.service_brake.at(time);
  c.drive.parking_brake = in.parking_brake.at(time) > 0.5;
  c.drive.diff_lock = in.diff_lock.at(time) > 0.5;
  c.drive.front_drive = in.front_drive.at(time) > 0.5;
  trailer_brake_ = in.trailer_brake.at(time);
  c.rear_lift_m = in.lift_m.at(time);
  c.front_lift_m = in.front_lift_m.at(time);
  c.draft_control = s_.implements.draft_control;
  if (!in.drawbar_pull_N.empty()) {
    drawbar_.pull_N = in.drawbar_pull_N.at(time);
    if (drawbar_.kind == vehicle::DrawbarKind::none) drawbar_.kind = vehicle::DrawbarKind::constant;
    tractor_.set_drawbar(drawbar_);
  }
  return c;
}

RunSummary run_loop(Simulation& simulation, const std::vector<RunObserver*>& observers,
                    const std::atomic<bool>* interrupt) {
  const Scenario& s = simulation.scenario();
  vehicle::Tractor& tractor = simulation.tractor();
  RunSummary summary;
  summary.scenario = s.name;

  ScenarioControls controls(simulation.compiled(), tractor);
  std::optional<PathFollower> course_line;  // for the path deviation, also when driven open-loop
  if (s.course.centreline.size() >= 2) course_line.emplace(s.course.centreline, PathFollowerParams{});

  const double dt = s.time_step_s;
  const long steps = std::lround(s.duration_s / dt);
  const long row_every = std::max(1L, std::lround(1.0 / (s.output_rate_hz * dt)));
  StepState st;
  st.tractor = &tractor;
  st.dt_s = dt;
  double last_row_t = 0.0;
  Eigen::Vector3d last_row_velocity = tractor.velocity();

  long k = 0;
  for (; k < steps; ++k) {
    const double time = k * dt;
    if (interrupt != nullptr && interrupt->load()) {
      summary.interrupted = true;
      summary.stop_reason = "interrupted";
      break;
    }
    st.controls = &controls.at(time, dt);
    st.time_s = time;
    st.platform_angle_rad = simulation.tilt_platform(time);  // gravity for this step
    for (RunObserver* o : observers) o->before_step(st, summary);

    const bool running = simulation.step(*st.controls, controls.trailer_brake());
    st.time_s = time + dt;
    measure(st, simulation, course_line);
    StopRequest stop;
    if (!running) {
      stop.stop = true;
      const bool trailer_rolled =
          simulation.trailer() != nullptr && simulation.trailer()->events().count(sim::EventKind::rollover) > 0;
      summary.stop_reason = tractor.events().count(sim::EventKind::frame_ground_contact) > 0 ? "ground contact"
                            : trailer_rolled                                                  ? "rollover"
                                                                                              : "numerical trouble";
    }
    for (RunObserver* o : observers) o->after_step(st, summary, stop);

    if ((k + 1) % row_every == 0 || stop.stop) {
      // The world-frame change of velocity over the row interval, projected on the chassis y axis:
      // the lateral acceleration an accelerometer on the chassis would read, less gravity.
      const double interval = st.time_s - last_row_t;
      if (interval > 0.0) st.lateral_acceleration_mps2 = (st.velocity - last_row_velocity).dot(st.rotation.col(1)) / interval;
      last_row_t = st.time_s;
      last_row_velocity = st.velocity;
      for (RunObserver* o : observers) o->on_row(st);
    }
    if (stop.stop) {
      ++k;
      break;
    }
  }
  summary.end_time_s = k * dt;
  if (k == 0) measure(st, simulation, course_line);  // no step taken: the start is the state
  for (RunObserver* o : observers) o->finish(st, summary);

  for (const sim::RunEvent& e : tractor.events().events())
    summary.events.push_back({std::string(sim::to_string(e.kind)), e.time_s, vehicle::event_wheel(e.wheel), e.value,
                              std::string(e.what)});
  // The trailer's own events: its wheels named in the text, so that none is taken for a tractor wheel.
  if (const vehicle::Trailer* trailer = simulation.trailer())
    for (const sim::RunEvent& e : trailer->events().events()) {
      const auto w = vehicle::trailer_event_wheel(e.wheel);
      summary.events.push_back({std::string(sim::to_string(e.kind)), e.time_s, std::nullopt, e.value,
                                (w ? std::string("trailer wheel ") + vehicle::name(*w) + ": " : std::string()) +
                                    std::string(e.what)});
    }
  std::stable_sort(summary.events.begin(), summary.events.end(),
                   [](const SummaryEvent& a, const SummaryEvent& b) { return a.time_s < b.time_s; });
  for (RunObserver* o : observers) o->close(summary);
  return summary;
}

}  // namespace offroad::scenarios
