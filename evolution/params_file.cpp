#include "evolution/params_file.hpp"

#include "io/json_fields.hpp"

#include <nlohmann/json.hpp>

namespace evonav::evolution {

using io::JsonFields;

nlohmann::json params_to_json(const controllers::ControllerParams& p) {
  nlohmann::json j = {{"neurons", p.neurons},
                      {"winner", controllers::to_string(p.winner)},
                      {"alpha0", p.alpha0},
                      {"tau", p.tau},
                      {"lamarckian", p.lamarckian},
                      {"kohonen_crossover", controllers::to_string(p.kohonen_crossover)},
                      {"kohonen_init", controllers::to_string(p.kohonen_init)},
                      {"kohonen_init_eps", p.kohonen_init_eps},
                      {"normalise", controllers::to_string(p.normalise)},
                      {"conscience_c", p.conscience_c},
                      {"conscience_beta", p.conscience_beta},
                      {"alpha_schedule", controllers::to_string(p.alpha_schedule)},
                      {"kohonen_mutation", p.kohonen_mutation ? "on" : "off"},
                      {"neighbourhood", controllers::to_string(p.neighbourhood)},
                      {"neighbourhood_sigma0", p.neighbourhood_sigma0}};
  for (const auto& [k, v] : p.extra) j["extra"][k] = v;
  for (const auto& [k, v] : p.choices) j["extra"][k] = v;
  return j;
}

controllers::ControllerParams params_from_json(const nlohmann::json& j, const std::string& file,
                                               const std::string& where) {
  const JsonFields f(j, file, where);
  f.only({"neurons", "winner", "alpha0", "tau", "lamarckian", "kohonen_crossover", "kohonen_init", "kohonen_init_eps",
          "normalise", "conscience_c", "conscience_beta", "alpha_schedule", "kohonen_mutation", "neighbourhood",
          "neighbourhood_sigma0", "extra"});
  controllers::ControllerParams p;
  p.neurons = static_cast<int>(f.integer_or("neurons", p.neurons, 1, 1000));
  p.winner = f.choice("winner", controllers::kWinnerRuleNames, p.winner);
  p.alpha0 = f.number_or("alpha0", p.alpha0, 0.0, 1.0);
  p.tau = f.number_or("tau", p.tau, 1e-9, 1e12);
  p.lamarckian = f.boolean_or("lamarckian", p.lamarckian);
  p.kohonen_crossover = f.choice("kohonen_crossover", controllers::kKohonenCrossoverNames, p.kohonen_crossover);
  p.kohonen_init = f.choice("kohonen_init", controllers::kKohonenInitNames, p.kohonen_init);
  p.kohonen_init_eps = f.number_or("kohonen_init_eps", p.kohonen_init_eps, 1e-9, 1.0);
  p.normalise = f.choice("normalise", controllers::kNormaliseNames, p.normalise);
  p.conscience_c = f.number_or("conscience_c", p.conscience_c, 0.0, 1e6);
  p.conscience_beta = f.number_or("conscience_beta", p.conscience_beta, 0.0, 1.0);
  p.alpha_schedule = f.choice("alpha_schedule", controllers::kAlphaScheduleNames, p.alpha_schedule);
  p.kohonen_mutation = f.choice("kohonen_mutation", io::kOnOffNames, p.kohonen_mutation);
  p.neighbourhood = f.choice("neighbourhood", controllers::kNeighbourhoodNames, p.neighbourhood);
  p.neighbourhood_sigma0 = f.number_or("neighbourhood_sigma0", p.neighbourhood_sigma0, 1e-9, 1e6);
  if (f.has("extra")) {
    const JsonFields e = f.object("extra");
    for (const auto& [k, v] : e.json().items()) {
      if (v.is_string()) {
        p.choices[k] = v.get<std::string>();  // a named switch, which its kind checks
      } else {
        p.extra[k] = io::finite_number(v, e.field(k));
      }
    }
  }
  return p;
}

}  // namespace evonav::evolution
