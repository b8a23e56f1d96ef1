// Small trajectory helpers shared by the observables of the kinds (harness/kinds/<kind>/observe.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "demcheck/core/case.h"
#include "harness/observe/observables.h"
#include "demcheck/core/trajectory.h"

namespace demcheck::obs {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

// The body the test is about: the first free body of the case.
inline int moving_body(const Case& c) {
  for (std::size_t k = 0; k < c.bodies.size(); ++k)
    if (c.bodies[k].motion == Motion::free && c.bodies[k].shape != Shape::plate) return static_cast<int>(k);
  return 0;
}

inline int plate_body(const Case& c) {
  for (std::size_t k = 0; k < c.bodies.size(); ++k)
    if (c.bodies[k].shape == Shape::plate) return static_cast<int>(k);
  return -1;
}

// The body `moving` meets: the first other sphere, else the plate (-1 if neither), as the closed
// forms choose it (references/analytic/case_values.h, partner_of).
inline int partner_body(const Case& c, int moving) {
  for (std::size_t k = 0; k < c.bodies.size(); ++k)
    if (static_cast<int>(k) != moving && c.bodies[k].shape == Shape::sphere) return static_cast<int>(k);
  return plate_body(c);
}

inline bool joins(const ContactSample& s, int a, int b) {
  return (s.body_i == a && s.body_j == b) || (s.body_i == b && s.body_j == a);
}

inline bool touching(const Frame& f, int a, int b) {
  return std::any_of(f.contacts.begin(), f.contacts.end(), [&](const ContactSample& s) { return joins(s, a, b); });
}

inline Vec3 tangential(const Vec3& v, const Vec3& unit_normal) { return v - v.dot(unit_normal) * unit_normal; }

// The first contact between two bodies: frames [begin, end) touch; end is the first frame after.
struct ContactSpan {
  bool began = false;
  bool ended = false;
  std::size_t begin = 0;
  std::size_t end = 0;
};

inline ContactSpan contact_span(const Trajectory& t, int a, int b) {
  ContactSpan span;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const bool touch = touching(t.frames[k], a, b);
    if (!span.began && touch) {
      span.began = true;
      span.begin = k;
    } else if (span.began && !touch) {
      span.ended = true;
      span.end = k;
      return span;
    }
  }
  return span;
}

// Time at which f(frame) crosses zero between two frames, by linear interpolation.
template <class F>
double zero_crossing(const Frame& a, const Frame& b, F f) {
  const double fa = f(a), fb = f(b);
  if (fa == fb) return b.time;
  return a.time + (b.time - a.time) * fa / (fa - fb);
}

// The stop: the first frame at which the body's speed falls below `speed` after having been above
// it (frames.size() if never). The first crossing, not "below for good": a compliant tangential
// spring that was loaded at the Coulomb limit recoils after the stop (by F/k_t, ~1e-4 m here),
// which is a property of the contact model, not part of the slide.
template <class F>
std::size_t first_fall_below(const Trajectory& t, double threshold, F quantity) {
  bool moving = false;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const double q = quantity(t.frames[k]);
    if (q >= threshold) moving = true;
    else if (moving) return k;
  }
  return t.frames.size();
}

inline std::size_t stop_frame(const Trajectory& t, int body, double speed) {
  return first_fall_below(t, speed, [&](const Frame& f) { return f.bodies[body].velocity.norm(); });
}

// Mean and relative spread (max - min) / mean of a per-contact quantity over [from, to).
struct Spread {
  double mean = kNaN;
  double relative = kNaN;
};

template <class F>
Spread torque_spread(const Trajectory& t, int a, int b, double from, double to, F quantity) {
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  long count = 0;
  for (const Frame& f : t.frames) {
    if (!(f.time >= from && f.time < to)) continue;
    double value = 0.0;  // a box has several contact points: sum them
    bool any = false;
    for (const ContactSample& s : f.contacts)
      if (joins(s, a, b)) {
        value += quantity(s);
        any = true;
      }
    if (!any) continue;
    sum += value;
    lo = std::min(lo, value);
    hi = std::max(hi, value);
    ++count;
  }
  Spread s;
  if (count == 0) return s;
  s.mean = sum / static_cast<double>(count);
  s.relative = s.mean != 0.0 ? (hi - lo) / s.mean : kNaN;
  return s;
}

}  // namespace demcheck::obs
