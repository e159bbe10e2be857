// The movement models and their parameters (SPEC section 3).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace antsar {

enum class Model { Random, AA, IAA, IAAB, IAAR };

const char* model_name(Model m);  // "random", "AA", "iAA", "iAA-B", "iAA-R"
std::optional<Model> parse_model(std::string_view name);

struct ModelParams {
  Model model = Model::IAA;
  double c = 20.0;          // weight offset
  double alpha = 2.0;       // weight exponent
  double tau = 1.0;         // deposit per tick
  double aa_cap = 5.0;      // AA reads min(n, aa_cap); 0 = unbounded
  double cap = 0.0;         // saturation for every model; 0 = off
  double evaporation = 0.0; // rho: map *= 1 - rho every tick
  int range_r = 1;          // iAA-R averaging radius (Chebyshev)
  double beacon_b = 20.0;   // iAA-B prior scale B
  bool allow_stay = true;   // "stay" is a candidate move
};

}  // namespace antsar
