#include "systems/reward/classifier_training.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "engine/core/random.h"
#include "engine/nn/adam.h"
#include "engine/pipeline/config_node.h"
#include "engine/pipeline/scalar_format.h"

namespace ohprl {
namespace {

double ratio(std::size_t num, std::size_t den) {
  return den == 0 ? 1.0 : static_cast<double>(num) / static_cast<double>(den);
}

struct Splits {
  std::vector<std::size_t> training, validation, holdout;
  std::size_t episodes = 0;
};

// whole episodes to each part, in a seeded random order, so neighbouring (near-identical) steps
// of one episode never sit on both sides of a split
Splits split_by_episode(const RewardLabels& labels, const ClassifierSettings& s) {
  std::map<std::int64_t, std::vector<std::size_t>> by_episode;
  for (std::size_t i = 0; i < labels.count(); ++i) by_episode[labels.episodes[i]].push_back(i);
  std::vector<const std::vector<std::size_t>*> episodes;
  for (const auto& [id, rows] : by_episode) episodes.push_back(&rows);
  RandomStream rng(s.seed ^ 0x5eed5eedull);
  for (std::size_t i = episodes.size(); i > 1; --i)
    std::swap(episodes[i - 1], episodes[rng.below(i)]);
  Splits out;
  out.episodes = episodes.size();
  const auto n = static_cast<double>(episodes.size());
  const auto holdout = static_cast<std::size_t>(std::round(s.holdout * n));
  const auto validation = static_cast<std::size_t>(std::round(s.validation * n));
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    std::vector<std::size_t>& into =
        i < holdout ? out.holdout : (i < holdout + validation ? out.validation : out.training);
    into.insert(into.end(), episodes[i]->begin(), episodes[i]->end());
  }
  for (auto* part : {&out.training, &out.validation, &out.holdout})
    std::sort(part->begin(), part->end());
  return out;
}

std::size_t positives_in(const RewardLabels& labels, const std::vector<std::size_t>& rows) {
  std::size_t n = 0;
  for (std::size_t i : rows) n += labels.labels[i];
  return n;
}

std::vector<double> probabilities(const RewardModel& model, const RewardLabels& labels,
                                  const std::vector<std::size_t>& which) {
  std::vector<double> raw;
  raw.reserve(which.size() * labels.width);
  for (std::size_t i : which) {
    raw.insert(raw.end(), labels.rows.begin() + static_cast<std::ptrdiff_t>(i * labels.width),
               labels.rows.begin() + static_cast<std::ptrdiff_t>((i + 1) * labels.width));
  }
  nn::Matrix<float> x;
  nn::MlpTape<float> tape;
  model.standardize(raw.data(), which.size(), x);
  model.logits(x, tape);
  std::vector<double> p(which.size());
  for (std::size_t c = 0; c < which.size(); ++c) {
    p[c] = sigmoid(static_cast<double>(tape.output(0, static_cast<Eigen::Index>(c))));
  }
  return p;
}

// the rows whose episode's next row is a success
std::vector<bool> before_success(const RewardLabels& labels) {
  std::vector<bool> before(labels.count(), false);
  std::map<std::int64_t, std::size_t> last;  // each episode's latest row so far
  for (std::size_t i = 0; i < labels.count(); ++i) {
    const auto it = last.find(labels.episodes[i]);
    if (it != last.end() && labels.labels[i] != 0) before[it->second] = true;
    last[labels.episodes[i]] = i;
  }
  return before;
}

// `before`: before_success(labels), found once for every threshold tried
Confusion confusion(const std::vector<double>& p, const RewardLabels& labels,
                    const std::vector<std::size_t>& which, double threshold,
                    const std::vector<bool>& before) {
  Confusion c;
  for (std::size_t k = 0; k < which.size(); ++k) {
    const bool predicted = p[k] > threshold, actual = labels.labels[which[k]] != 0;
    if (predicted && actual) ++c.true_positives;
    if (predicted && !actual) ++c.false_positives;
    if (predicted && !actual && before[which[k]]) ++c.early_positives;
    if (!predicted && actual) ++c.false_negatives;
    if (!predicted && !actual) ++c.true_negatives;
  }
  return c;
}

}  // namespace

const std::vector<double>& threshold_candidates() {
  static const std::vector<double> candidates = [] {
    std::vector<double> t;
    for (int step = 50; step <= 99; ++step) t.push_back(step / 100.0);
    for (double high : {0.995, 0.998, 0.999, 0.9995, 0.9999}) t.push_back(high);
    return t;
  }();
  return candidates;
}

ThresholdChoice choose_threshold(const std::vector<double>& p, const RewardLabels& labels,
                                 const std::vector<std::size_t>& which, double min_precision) {
  ThresholdChoice best;
  double best_precision = -1.0;
  const std::vector<bool> before = before_success(labels);
  for (double t : threshold_candidates()) {
    const Confusion c = confusion(p, labels, which, t, before);
    if (c.true_positives == 0) continue;
    if (c.precision() >= min_precision) return {t, true};
    if (c.precision() > best_precision) {
      best_precision = c.precision();
      best.threshold = t;
    }
  }
  if (best.threshold < 0.0) {
    throw std::invalid_argument(
        "the trained classifier finds none of the validation part's successes at any threshold "
        "from " +
        format_double(threshold_candidates().front()) + " to " +
        format_double(threshold_candidates().back()));
  }
  return best;
}

double Confusion::accuracy() const {
  return ratio(true_positives + true_negatives, count());
}
double Confusion::precision() const {
  return ratio(true_positives, true_positives + false_positives);
}
double Confusion::recall() const {
  return ratio(true_positives, true_positives + false_negatives);
}

double binary_cross_entropy(const nn::Matrix<float>& logits, const std::vector<float>& labels,
                            nn::Matrix<float>* gradient) {
  const Eigen::Index n = logits.cols();
  if (gradient != nullptr) gradient->resize(1, n);
  double loss = 0.0;
  for (Eigen::Index c = 0; c < n; ++c) {
    const double z = logits(0, c), y = labels[static_cast<std::size_t>(c)];
    // log(1 + e^-|z|) + max(z, 0) - y z: finite for any z
    loss += std::log1p(std::exp(-std::abs(z))) + std::max(z, 0.0) - y * z;
    if (gradient != nullptr) (*gradient)(0, c) = static_cast<float>((sigmoid(z) - y) / n);
  }
  return loss / static_cast<double>(n);
}

Confusion evaluate_classifier(const RewardModel& model, const RewardLabels& labels,
                              const std::vector<std::size_t>& which) {
  return confusion(probabilities(model, labels, which), labels, which, model.threshold,
                   before_success(labels));
}

RewardModel train_reward_classifier(const RewardLabels& labels, const ClassifierSettings& s,
                                    ClassifierReport& report) {
  if (labels.width == 0 || labels.count() == 0) throw std::invalid_argument("no labelled steps");
  const Splits splits = split_by_episode(labels, s);
  report = ClassifierReport{};
  report.episodes = splits.episodes;
  report.training_rows = splits.training.size();
  report.validation_rows = splits.validation.size();
  report.holdout_rows = splits.holdout.size();
  report.training_positives = positives_in(labels, splits.training);
  report.validation_positives = positives_in(labels, splits.validation);
  report.holdout_positives = positives_in(labels, splits.holdout);
  auto need_both = [&](const char* part, std::size_t rows, std::size_t positives) {
    if (positives == 0 || positives == rows) {
      throw std::invalid_argument(std::string("the ") + part + " part has " +
                                  std::to_string(positives) + " successes in " +
                                  std::to_string(rows) + " steps; record more episodes (" +
                                  std::to_string(labels.positives()) + " successes in all)");
    }
  };
  need_both("training", report.training_rows, report.training_positives);
  need_both("validation", report.validation_rows, report.validation_positives);
  need_both("held-out", report.holdout_rows, report.holdout_positives);

  for (std::int64_t width : s.hidden) {
    if (width < 1 || width > 4096) throw std::invalid_argument("hidden widths are 1 to 4096");
  }
  if (s.hidden.empty()) throw std::invalid_argument("hidden lists at least one width");
  RewardModel model(labels.source, labels.features,
                    std::vector<Eigen::Index>(s.hidden.begin(), s.hidden.end()));
  // standardisation from the training part; a constant feature keeps unit scale
  const std::size_t w = labels.width;
  std::vector<double> sum(w, 0.0), square(w, 0.0);
  for (std::size_t i : splits.training) {
    for (std::size_t k = 0; k < w; ++k) {
      const double v = labels.rows[i * w + k];
      sum[k] += v;
      square[k] += v * v;
    }
  }
  const auto n = static_cast<double>(splits.training.size());
  for (std::size_t k = 0; k < w; ++k) {
    const double mean = sum[k] / n, var = std::max(0.0, square[k] / n - mean * mean);
    model.mean[k] = static_cast<float>(mean);
    model.inv_std[k] = var > 1e-12 ? static_cast<float>(1.0 / std::sqrt(var)) : 1.0f;
  }
  RandomStream init(s.seed ^ 0x1a17ull);
  model.network().initialize(model.parameters(), init);

  std::vector<std::size_t> pos, neg;
  for (std::size_t i : splits.training) (labels.labels[i] ? pos : neg).push_back(i);
  nn::Adam<float> adam(model.parameters().size(), {s.learning_rate, 0.9, 0.999, 1e-8});
  RandomStream rng(s.seed);
  const auto batch = static_cast<std::size_t>(s.batch);
  std::vector<double> raw(batch * w);
  std::vector<float> y(batch);
  nn::Matrix<float> x, d_logits;
  nn::MlpTape<float> tape;
  double recent = 0.0;
  for (std::int64_t step = 0; step < s.steps; ++step) {
    for (std::size_t b = 0; b < batch; ++b) {
      const bool positive = b % 2 == 0;
      const std::vector<std::size_t>& from = positive ? pos : neg;
      const std::size_t row = from[rng.below(from.size())];
      std::copy_n(labels.rows.begin() + static_cast<std::ptrdiff_t>(row * w), w,
                  raw.begin() + static_cast<std::ptrdiff_t>(b * w));
      y[b] = positive ? 1.0f : 0.0f;
    }
    model.standardize(raw.data(), batch, x);
    model.logits(x, tape);
    const double loss = binary_cross_entropy(tape.output, y, &d_logits);
    if (step >= s.steps - 100) recent += loss;
    model.parameters().zero_grad();
    model.network().backward(model.parameters(), tape, d_logits, nullptr,
                             &model.parameters().grads());
    adam.step(model.parameters());
  }
  report.final_loss = recent / static_cast<double>(std::min<std::int64_t>(100, s.steps));
  if (!std::isfinite(report.final_loss)) {
    throw std::invalid_argument("training diverged (non-finite loss); try a lower learning rate");
  }

  const ThresholdChoice choice = choose_threshold(probabilities(model, labels, splits.validation),
                                                  labels, splits.validation, s.min_precision);
  model.threshold = choice.threshold;
  report.precision_reached = choice.reached;
  report.validation = evaluate_classifier(model, labels, splits.validation);
  report.holdout = evaluate_classifier(model, labels, splits.holdout);
  return model;
}

ClassifierSettings read_classifier_settings(const std::string& path) {
  const ConfigNode doc = ConfigNode::parse_file(path);
  ClassifierSettings settings;
  if (doc.is_null()) return settings;  // an empty file: the defaults
  if (!doc.is_map()) param_detail::fail_kind(doc, "", "a map of classifier training settings");
  ParamReader reader(&doc, "", doc.mark());
  settings.visit(reader);
  reader.finish();
  for (std::int64_t width : settings.hidden) {
    if (width < 1 || width > 4096) {
      throw ConfigError(doc.find("hidden")->mark(), "hidden", "widths are 1 to 4096");
    }
  }
  return settings;
}

}  // namespace ohprl
