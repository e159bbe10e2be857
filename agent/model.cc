#include "agent/model.h"

namespace antsar {

const char* model_name(Model m) {
  switch (m) {
    case Model::Random: return "random";
    case Model::AA: return "AA";
    case Model::IAA: return "iAA";
    case Model::IAAB: return "iAA-B";
    case Model::IAAR: return "iAA-R";
  }
  return "?";
}

std::optional<Model> parse_model(std::string_view name) {
  for (Model m : {Model::Random, Model::AA, Model::IAA, Model::IAAB, Model::IAAR}) {
    if (name == model_name(m)) return m;
  }
  return std::nullopt;
}

}  // namespace antsar
