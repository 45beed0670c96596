#include "evolution/search/restarts.hpp"

#include "evolution/random.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace evonav::evolution {

std::vector<SearchSetting> restart_settings() {
  return {SearchSetting::choice("restarts", {"none", "ipop", "bipop"},
                                "restart a stalled strategy: none; ipop doubles the population; bipop also runs "
                                "small populations with a random smaller step")
              .written_when_changed(),
          SearchSetting::integer("restart_patience", 0, 0, 1'000'000,
                                 "also restart after this many validations without a better validation objective "
                                 "(0: off)")
              .written_when_changed(),
          SearchSetting::number("restart_floor", 0.0, 0.0, 1.0,
                                "the patience spares a restart whose validation reach has reached this share (0: "
                                "it spares none)")
              .written_when_changed()};
}

void check_restarts(const SearchSettings& s, const std::string& algorithm, bool declared, bool validated,
                    const std::string& where) {
  const auto& mode = s.choice("restarts");
  if (mode != "none" && !declared) {
    throw io::InputError(
        fmt::format("{}: restarts: '{}' needs algorithm cmaes or xnes, whose step size adapts (this "
                    "run: {}); openai_es keeps its step fixed and the genetic searches keep no "
                    "distribution to restart",
                    where, mode, algorithm));
  }
  if (s.integer("restart_patience") > 0 && mode == "none") {
    throw io::InputError(
        fmt::format("{}: restart_patience: {} needs restarts ipop or bipop", where, s.integer("restart_patience")));
  }
  if (s.number("restart_floor") > 0.0 && s.integer("restart_patience") == 0) {
    throw io::InputError(fmt::format("{}: restart_floor: {} needs restart_patience", where, s.number("restart_floor")));
  }
  if (s.integer("restart_patience") > 0 && !validated) {
    throw io::InputError(fmt::format("{}: restart_patience: needs validation_mazes", where));
  }
}

std::string shape_stall(const StrategyShape& s, int generation) {
  const std::size_t n = s.mean.size();
  bool small = true;  // tolx: every coordinate's deviation and the path below TolX sigma0
  for (std::size_t i = 0; i < n; ++i) {
    const double path = s.path.empty() ? 0.0 : std::abs(s.path[i]);
    small = small && s.sigma * std::max(path, std::sqrt(s.cov_diagonal[i])) < kTolX * s.sigma0;
  }
  if (small) return "tolx";
  const std::size_t axis = static_cast<std::size_t>(generation) % n;
  bool moves = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double step = 0.1 * s.sigma * s.scale[axis] * s.basis(i, axis);
    moves = moves || s.mean[i] + step != s.mean[i];
  }
  if (!moves) return "noeffectaxis";
  for (std::size_t i = 0; i < n; ++i) {
    if (s.mean[i] + 0.2 * s.sigma * std::sqrt(s.cov_diagonal[i]) == s.mean[i]) return "noeffectcoord";
  }
  const auto [lo, hi] = std::minmax_element(s.scale.begin(), s.scale.end());
  if (*hi * *hi > kConditionCov * *lo * *lo) return "conditioncov";
  return {};
}

namespace {

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : (v[m - 1] + v[m]) / 2.0;
}

std::size_t ceil_div(std::size_t a, std::size_t b) { return (a + b - 1) / b; }

}  // namespace

void FitnessHistory::add(const std::vector<double>& fitness) {
  best_.push_back(*std::max_element(fitness.begin(), fitness.end()));
  median_.push_back(median_of(fitness));
  last_ = fitness;
  ++generations_;
  if (best_.size() > kStagnationMost) {
    best_.erase(best_.begin());
    median_.erase(median_.begin());
  }
}

bool FitnessHistory::tolfun(std::size_t n, std::size_t lambda) const {
  const std::size_t window = 10 + ceil_div(30 * n, lambda);
  if (best_.size() < window) return false;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = best_.size() - window; i < best_.size(); ++i) {
    lo = std::min(lo, best_[i]);
    hi = std::max(hi, best_[i]);
  }
  for (const double f : last_) {
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  return hi - lo < kTolFun;
}

bool FitnessHistory::stagnation(std::size_t n, std::size_t lambda) const {
  const std::size_t least = 120 + ceil_div(30 * n, lambda);
  if (generations_ < least) return false;
  const std::size_t window = std::min({std::max(least, ceil_div(generations_, 5)), kStagnationMost, best_.size()});
  const std::size_t k = ceil_div(3 * window, 10);
  const auto no_better = [&](const std::vector<double>& h) {
    const auto begin = h.end() - static_cast<std::ptrdiff_t>(window);
    const std::vector<double> oldest(begin, begin + static_cast<std::ptrdiff_t>(k));
    const std::vector<double> newest(h.end() - static_cast<std::ptrdiff_t>(k), h.end());
    return median_of(newest) <= median_of(oldest);  // larger is better
  };
  return no_better(best_) && no_better(median_);
}

nlohmann::json FitnessHistory::state() const {
  return {{"best", best_}, {"median", median_}, {"last", last_}, {"generations", generations_}};
}

void FitnessHistory::restore(const io::JsonFields& f) {
  generations_ = static_cast<std::size_t>(f.integer("generations", 0, 1'000'000'000));
  const std::size_t kept = std::min(generations_, kStagnationMost);
  best_ = state_numbers(f, "best", kept);
  median_ = state_numbers(f, "median", kept);
  last_ = state_numbers(f, "last", f.require("last").is_array() ? f.require("last").size() : 0);
}

namespace {

// One restart of a run: restarts.csv's row.
struct RestartRow {
  int restart = 0, first_generation = 1, population = 0;
  long long evaluations = 0;
  double sigma = 0.0;
  std::string regime;    // first, large or small
  std::string ended_by;  // the trigger that ended it; empty while it runs
  bool validated = false;
  double best_validation = 0.0;  // its best validation objective, when validated
  double best_reached = 0.0;     // the best reach of its validations (restart_floor), in the state only
};

nlohmann::json row_json(const RestartRow& r) {
  nlohmann::json j = {{"restart", r.restart},       {"first_generation", r.first_generation},
                      {"population", r.population}, {"evaluations", r.evaluations},
                      {"sigma", r.sigma},           {"regime", r.regime},
                      {"ended_by", r.ended_by}};
  if (r.validated) j["best_validation"] = r.best_validation;
  if (r.best_reached > 0.0) j["best_reached"] = r.best_reached;
  return j;
}

RestartRow row_from(const io::JsonFields& f) {
  RestartRow r;
  r.restart = static_cast<int>(f.integer("restart", 0, 1'000'000));
  r.first_generation = static_cast<int>(f.integer("first_generation", 1, 1'000'000'000));
  r.population = static_cast<int>(f.integer("population", 1, std::numeric_limits<int>::max()));
  r.evaluations = f.integer("evaluations", 0, std::numeric_limits<long long>::max());
  r.sigma = f.number("sigma", std::numeric_limits<double>::min(), std::numeric_limits<double>::max());
  r.regime = f.string("regime");
  if (r.regime != "first" && r.regime != "large" && r.regime != "small")
    f.fail("regime", "expected first, large or small");
  r.ended_by = f.string_or("ended_by", "");
  r.best_reached = f.number_or("best_reached", 0.0, 0.0, 1.0);
  r.validated = f.has("best_validation");
  if (r.validated)
    r.best_validation =
        f.number("best_validation", -std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  return r;
}

class Restarts final : public SearchAlgorithm {
 public:
  Restarts(const SearchSetup& s, std::string name, StrategyMaker make)
      : setup_(s),
        name_(std::move(name)),
        make_(std::move(make)),
        mode_(s.settings.choice("restarts")),
        patience_(s.settings.integer("restart_patience")),
        floor_(s.settings.number("restart_floor")),
        sigma0_(s.settings.number("es_initial_sigma")) {
    rows_.push_back({0, 1, s.population, 0, sigma0_, "first", ""});
    inner_ = make_(setup_of(rows_.back()));
  }

  std::vector<std::vector<double>> ask(int generation) override {
    if (!pending_.empty()) begin(generation);
    auto out = inner_->ask(generation);
    rows_.back().evaluations += static_cast<long long>(out.size());
    return out;
  }

  void tell(const std::vector<double>& fitness, const std::vector<std::vector<double>>& behaviour) override {
    inner_->tell(fitness, behaviour);
    history_.add(fitness);
    pending_ = trigger();
  }

  void validated(double objective, double reached) override {
    auto& r = rows_.back();
    r.best_reached = std::max(r.best_reached, reached);
    if (!r.validated || objective > r.best_validation) {
      r.validated = true;
      r.best_validation = objective;
      since_better_ = 0;
    } else {
      ++since_better_;
    }
    const bool spared = floor_ > 0.0 && r.best_reached >= floor_;  // it has found something: let it refine
    if (pending_.empty() && patience_ > 0 && since_better_ >= patience_ && !spared) pending_ = "patience";
  }

  int population() const override { return rows_.back().population; }
  int next_population() const override { return pending_.empty() ? population() : plan(rows_.size()).population; }

  nlohmann::json state() const override {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : rows_) rows.push_back(row_json(r));
    return {{"algorithm", name_},
            {"restarts", mode_},
            {"rows", rows},
            {"pending", pending_},
            {"since_better", since_better_},
            {"history", history_.state()},
            {"strategy", inner_->state()}};
  }

  void restore(const nlohmann::json& j) override {
    const io::JsonFields f(j, "checkpoint", "search");
    if (f.string("algorithm") != name_) f.fail("algorithm", fmt::format("expected '{}' (the run's algorithm)", name_));
    if (f.string_or("restarts", "none") != mode_)
      f.fail("restarts", fmt::format("expected '{}' (the run's restarts)", mode_));
    const auto& rows = f.require("rows");
    if (!rows.is_array() || rows.empty()) f.fail("rows", "expected an array of at least one restart");
    rows_.clear();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      rows_.push_back(row_from(io::JsonFields(rows[i], "checkpoint", fmt::format("search.rows[{}]", i))));
      if (rows_.back().restart != static_cast<int>(i)) f.fail("rows", fmt::format("row {} is not restart {}", i, i));
    }
    pending_ = f.string_or("pending", "");
    since_better_ = static_cast<int>(f.integer("since_better", 0, 1'000'000'000));
    history_.restore(f.object("history"));
    inner_ = make_(setup_of(rows_.back()));
    inner_->restore(f.require("strategy"));
  }

  std::vector<std::pair<std::string, std::string>> files() const override {
    auto out = inner_->files();
    std::string csv =
        "restart,first_generation,evaluations,episodes,population,sigma,regime,ended_by,best_validation\n";
    for (const auto& r : rows_) {
      const std::string ended = !r.ended_by.empty() ? r.ended_by : !pending_.empty() ? pending_ : "run end";
      csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.restart, r.first_generation, r.evaluations,
                         r.evaluations * setup_.episodes_per_evaluation, r.population, io::number(r.sigma), r.regime,
                         ended, r.validated ? io::number(r.best_validation) : "");
    }
    out.emplace_back("restarts.csv", std::move(csv));
    return out;
  }

 private:
  struct Plan {
    int population;
    double sigma;
    std::string regime;
  };

  // Restart r's population, step size and regime, from the restarts before it.
  Plan plan(std::size_t r) const {
    int large_runs = 0;  // the first and the large ones
    long long large_spent = 0, small_spent = 0;
    for (const auto& row : rows_) {
      if (row.regime == "small") {
        small_spent += row.evaluations;
      } else {
        ++large_runs;
        if (row.regime == "large") large_spent += row.evaluations;
      }
    }
    const double lambda0 = setup_.population;
    const double next_large = std::min(lambda0 * std::pow(2.0, large_runs), 1e7);
    if (mode_ == "bipop" && small_spent < large_spent) {
      Rng rng = stream(setup_.seed, "bipop", static_cast<std::uint64_t>(r));
      const double u = rng.uniform();
      const int lambda = static_cast<int>(std::floor(lambda0 * std::pow(0.5 * next_large / lambda0, u * u)));
      return {std::max(lambda, setup_.population), sigma0_ * std::pow(10.0, -2.0 * u), "small"};
    }
    return {static_cast<int>(next_large), sigma0_, "large"};
  }

  SearchSetup setup_of(const RestartRow& row) const {
    SearchSetup s = setup_;
    s.population = row.population;
    s.settings.set("es_initial_sigma", row.sigma);
    if (row.restart > 0) s.seed = stream_seed(setup_.seed, "restart", static_cast<std::uint64_t>(row.restart));
    return s;
  }

  void begin(int generation) {
    rows_.back().ended_by = pending_;
    const auto p = plan(rows_.size());
    rows_.push_back({static_cast<int>(rows_.size()), generation, p.population, 0, p.sigma, p.regime, ""});
    inner_ = make_(setup_of(rows_.back()));
    history_ = FitnessHistory{};
    since_better_ = 0;
    pending_.clear();
  }

  // The generations a restart may run: BIPOP's small ones half the last large run's evaluations, the others BBOB's
  // 100 + 50 (n + 3)^2 / sqrt(lambda).
  double most_generations() const {
    const auto& row = rows_.back();
    const double n = static_cast<double>(setup_.bounds.size());
    if (row.regime != "small") return 100.0 + 50.0 * (n + 3.0) * (n + 3.0) / std::sqrt(row.population);
    long long last_large = 0;
    for (const auto& r : rows_) {
      if (r.regime == "large") last_large = r.evaluations;
    }
    return 0.5 * static_cast<double>(last_large) / row.population;
  }

  std::string trigger() const {
    const std::size_t n = setup_.bounds.size(), lambda = static_cast<std::size_t>(population());
    if (history_.tolfun(n, lambda)) return "tolfun";
    auto why = inner_->stalled(static_cast<int>(history_.generations()));
    if (!why.empty()) return why;
    if (history_.stagnation(n, lambda)) return "stagnation";
    if (static_cast<double>(history_.generations()) >= most_generations()) return "maxiter";
    return {};
  }

  SearchSetup setup_;
  std::string name_;
  StrategyMaker make_;
  std::string mode_;
  int patience_;
  double floor_;
  double sigma0_;
  std::vector<RestartRow> rows_;
  std::unique_ptr<SearchAlgorithm> inner_;
  FitnessHistory history_;
  std::string pending_;  // the trigger that restarts the strategy at the next ask
  int since_better_ = 0;
};

}  // namespace

std::unique_ptr<SearchAlgorithm> with_restarts(const SearchSetup& setup, const std::string& name,
                                               const StrategyMaker& make) {
  if (setup.settings.choice("restarts") == "none") return make(setup);
  return std::make_unique<Restarts>(setup, name, make);
}

}  // namespace evonav::evolution
