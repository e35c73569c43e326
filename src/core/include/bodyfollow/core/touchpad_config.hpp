#pragma once
// Touchpad press detection (Algorithm 1, lines 13-15).
namespace bodyfollow::core {

struct TouchpadConfig {
  double dead_zone = 0.1;
  double dominance = 0.2;
  friend bool operator==(const TouchpadConfig&, const TouchpadConfig&) = default;

  template <class V>
  void describe(V& v) {
    v.number("dead_zone", dead_zone, "", 0.0, 0.9,
             "An axis counts only when the pad is pressed and |axis| exceeds this (public "
             "baseline 0.1).");
    v.number("dominance", dominance, "", 0.0, 1.0,
             "One axis wins over the other when it exceeds it by this much (public baseline "
             "0.2, right pad: torso vs rotation). On the left pad, neither winning means a "
             "diagonal.");
  }
};

}  // namespace bodyfollow::core
