// The tractor's four wheels and two axles by name. Code that means "the rear left wheel" says
// Wheel::rear_left, and a value held per wheel lives in a PerWheel, which only a Wheel indexes:
// an axle, a side or a number cannot be mistaken for a wheel, and `i < 2` never has to mean front.
//
// The order front left, front right, rear left, rear right is part of the outputs (the time
// series' columns fl, fr, rl, rr, the summary's event wheels): it is the order of all_wheels, of
// every loop over the wheels and of PerWheel's storage.
#pragma once

#include <array>
#include <cstddef>
#include <optional>

namespace offroad::vehicle {

enum class Wheel : int { front_left, front_right, rear_left, rear_right };
enum class Axle : int { front, rear };

inline constexpr std::array<Wheel, 4> all_wheels{Wheel::front_left, Wheel::front_right, Wheel::rear_left,
                                                 Wheel::rear_right};
inline constexpr std::array<Axle, 2> all_axles{Axle::front, Axle::rear};

// Position in all_wheels / all_axles: for storage that a Wheel or Axle cannot index itself
// (an Eigen row, a table laid out per axle).
constexpr std::size_t index(Wheel w) { return static_cast<std::size_t>(w); }
constexpr std::size_t index(Axle a) { return static_cast<std::size_t>(a); }

constexpr bool is_front(Wheel w) { return w == Wheel::front_left || w == Wheel::front_right; }
constexpr bool is_left(Wheel w) { return w == Wheel::front_left || w == Wheel::rear_left; }
constexpr Axle axle_of(Wheel w) { return is_front(w) ? Axle::front : Axle::rear; }
constexpr Wheel left_wheel(Axle a) { return a == Axle::front ? Wheel::front_left : Wheel::rear_left; }
constexpr Wheel right_wheel(Axle a) { return a == Axle::front ? Wheel::front_right : Wheel::rear_right; }

// The short name of the outputs ("fl", "fr", "rl", "rr"). A C string, since it goes into printf
// formats as well as into CSV headers.
constexpr const char* name(Wheel w) {
  switch (w) {
    case Wheel::front_left: return "fl";
    case Wheel::front_right: return "fr";
    case Wheel::rear_left: return "rl";
    case Wheel::rear_right: return "rr";
  }
  return "?";  // only a number cast to Wheel from outside 0..3 gets here
}

// The words for legends and messages ("front left", ...).
constexpr const char* label(Wheel w) {
  switch (w) {
    case Wheel::front_left: return "front left";
    case Wheel::front_right: return "front right";
    case Wheel::rear_left: return "rear left";
    case Wheel::rear_right: return "rear right";
  }
  return "?";
}

// sim::Event::wheel (and the run summary's events) carry a wheel as a number, -1 for none: the sim
// layer below knows no vehicle. These two are the only conversions between that number and a Wheel.
constexpr int event_number(Wheel w) { return static_cast<int>(w); }
constexpr std::optional<Wheel> event_wheel(int number) {
  if (number < 0 || number >= static_cast<int>(all_wheels.size())) return std::nullopt;
  return static_cast<Wheel>(number);
}

// One value per wheel, indexed by Wheel and iterated in the order of all_wheels.
template <class T>
struct PerWheel {
  std::array<T, 4> values{};

  constexpr T& operator[](Wheel w) { return values[index(w)]; }
  constexpr const T& operator[](Wheel w) const { return values[index(w)]; }
  constexpr auto begin() { return values.begin(); }
  constexpr auto end() { return values.end(); }
  constexpr auto begin() const { return values.begin(); }
  constexpr auto end() const { return values.end(); }
};

}  // namespace offroad::vehicle
