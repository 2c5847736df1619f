#pragma once
// Small generated FOONs with shared sub-trees and alternative producers, for the tests
// that check optimal against an exhaustive enumeration of every subset of units.

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "foon/formats/formats.h"

namespace foon::search {

struct Generated {
  Foon foon;
  std::vector<AssignmentObject> kitchen;
  std::map<std::string, double> rates;
};

/// Objects o0..o11 ("o3" with the state "s"); o0..o2 are in the kitchen. Each unit takes
/// one to three objects and makes one or two others; motions m0..m13 each have a rate.
inline Generated generate(unsigned seed, std::size_t units) {
  std::mt19937 random(seed);
  const auto object = [](std::size_t i) { return "O\to" + std::to_string(i) + "\nS\ts\n"; };
  std::uniform_int_distribution<std::size_t> pick(0, 11), inputs(1, 3), outputs(1, 2);
  std::string text;
  for (std::size_t u = 0; u < units; ++u) {
    const std::size_t in = inputs(random), out = outputs(random);
    for (std::size_t k = 0; k < in; ++k) text += object(pick(random));
    text += "M\tm" + std::to_string(u) + "\n";
    // Outputs lean towards later objects, so that goals have deep trees.
    for (std::size_t k = 0; k < out; ++k) text += object(3 + random() % 9);
    text += "//\n";
  }
  Generated g{read_text(text, "g.txt", ObjectModel::assignment).foon, {}, {}};
  for (std::size_t i = 0; i < 3; ++i) g.kitchen.push_back({"o" + std::to_string(i), {"s"}, {}, {}});
  std::uniform_real_distribution<double> rate(0.1, 0.95);
  for (std::size_t u = 0; u < units; ++u) g.rates["m" + std::to_string(u)] = std::round(rate(random) * 100) / 100;
  return g;
}

}  // namespace foon::search
