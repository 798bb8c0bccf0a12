// locosim — the sweep file and its points (see sweep_definition.h).
#include "studies/sweep_definition.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "core/errors.h"

namespace locosim {
namespace {

const NumberRule kAnyNumber = NumberRule::between(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), "");

bool isColumnName(const std::string& name) {
  if (name.empty() || name.size() > 200) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '[' || c == ']';
  });
}

/// `key` or `keys` of an axis or a sampled parameter.
std::vector<SweptKey> readKeys(const ConfigNode& node) {
  const bool one = node.has("key"), many = node.has("keys");
  if (one == many) node.fail(one ? "keys" : "key", "give exactly one of 'key' (a config key path) and 'keys' (a list of {key, scale, offset})");
  std::vector<SweptKey> keys;
  if (one) {
    keys.push_back({node.text("key")});
  } else {
    for (const ConfigNode& entry : node.list("keys"))
      keys.push_back({entry.text("key"), entry.number("scale", 1.0, kAnyNumber), entry.number("offset", 0.0, kAnyNumber)});
  }
  for (const SweptKey& k : keys)
    if (k.key.empty() || k.key.find_first_of(" \t=") != std::string::npos)
      node.fail(one ? "key" : "keys", "'" + k.key + "' is not a config key path; expected names joined by '.', e.g. "
                                      "friction.conditions.dry.mu_s or friction.schedule[1].from_m");
  return keys;
}

std::string columnName(const ConfigNode& node, const std::vector<SweptKey>& keys) {
  if (node.has("name")) {
    const std::string name = node.text("name");
    if (!isColumnName(name)) node.fail("name", "expected a column name of letters, digits, '_', '-', '.'");
    return name;
  }
  if (keys.size() != 1) node.fail("keys", "several keys need a 'name' for their column");
  node.text("name", keys.front().key);
  return keys.front().key;
}

std::vector<std::string> axisValues(const ConfigNode& axis, bool numeric) {
  const bool list = axis.has("values"), range = axis.has("range");
  if (list == range) axis.fail(list ? "range" : "values", "give exactly one of 'values' (a list) and 'range' ({from, to, count} or {from, to, step})");
  std::vector<std::string> values;
  if (list) {
    if (numeric) {
      for (double v : axis.numberList("values", kAnyNumber)) values.push_back(ConfigNode::numberText(v));
    } else {
      values = axis.scalarList("values");
    }
    return values;
  }
  const ConfigNode r = axis.child("range");
  const double from = r.number("from", kAnyNumber), to = r.number("to", kAnyNumber);
  if (r.has("count") == r.has("step")) r.fail("count", "give exactly one of 'count' (values from 'from' to 'to' inclusive) and 'step'");
  if (r.has("count")) {
    const long long count = r.integer("count", 1, static_cast<long long>(kMaxSweepPoints));
    if (count == 1 && from != to) r.fail("count", "one value cannot span from " + ConfigNode::numberText(from) + " to " + ConfigNode::numberText(to));
    for (long long i = 0; i < count; ++i)
      values.push_back(ConfigNode::numberText(count == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1)));
  } else {
    const double step = r.number("step", NumberRule::positive(""));
    if (to < from) r.fail("to", "is below 'from' (" + ConfigNode::numberText(from) + "); a step range counts upwards");
    const double n = std::floor((to - from) / step * (1.0 + 1e-12) + 1e-9);
    if (n + 1.0 > static_cast<double>(kMaxSweepPoints)) r.fail("step", "gives more than " + std::to_string(kMaxSweepPoints) + " values");
    for (long long i = 0; i <= static_cast<long long>(n); ++i) values.push_back(ConfigNode::numberText(from + step * static_cast<double>(i)));
  }
  return values;
}

SampleDistribution readDistribution(const ConfigNode& p) {
  SampleDistribution d;
  const std::string kind = p.choice("distribution", {"uniform", "normal", "triangular"});
  const double inf = std::numeric_limits<double>::infinity();
  if (kind == "uniform") {
    d.kind = SampleDistribution::Kind::Uniform;
    d.low = p.number("low", kAnyNumber);
    d.high = p.number("high", kAnyNumber);
    if (!(d.high > d.low)) p.fail("high", "must be above low (" + ConfigNode::numberText(d.low) + ")");
  } else if (kind == "normal") {
    d.kind = SampleDistribution::Kind::Normal;
    d.mean = p.number("mean", kAnyNumber);
    d.std = p.number("std", NumberRule::positive(""));
    d.low = p.optionalNumber("low", kAnyNumber).value_or(-inf);
    d.high = p.optionalNumber("high", kAnyNumber).value_or(inf);
    if (!(d.high > d.low)) p.fail("high", "must be above low (" + ConfigNode::numberText(d.low) + ")");
    const double mass = standardNormalCdf((d.high - d.mean) / d.std) - standardNormalCdf((d.low - d.mean) / d.std);
    if (!(mass > 1e-9)) p.fail("low", "the truncation [low, high] holds almost none of the normal distribution's probability");
  } else {
    d.kind = SampleDistribution::Kind::Triangular;
    d.low = p.number("low", kAnyNumber);
    d.mode = p.number("mode", kAnyNumber);
    d.high = p.number("high", kAnyNumber);
    if (!(d.high > d.low)) p.fail("high", "must be above low (" + ConfigNode::numberText(d.low) + ")");
    if (d.mode < d.low || d.mode > d.high) p.fail("mode", "must lie in [low, high]");
  }
  return d;
}

std::string applyKey(const SweptKey& key, const std::string& value) {
  if (!key.transformed()) return value;
  return ConfigNode::numberText(key.offset + key.scale * std::stod(value));
}

SweepDefinition readSweep(const ConfigNode& root) {
  SweepDefinition sweep;
  sweep.file = root.fileName();
  sweep.description = root.text("description", "");
  sweep.name = root.text("name", std::filesystem::path(sweep.file).stem().string());
  if (sweep.name.empty() || !std::all_of(sweep.name.begin(), sweep.name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
      }))
    root.fail("name", "expected a name of letters, digits, '_' and '-' (it names the result files); give 'name:' when the file's name has other characters");
  sweep.base_config = root.filePath("base");

  std::map<std::string, std::string> who_sets;  // key → where, so that no key is set twice
  auto claim = [&](const ConfigNode& node, const std::string& field, const std::string& key, const std::string& by) {
    const auto [at, fresh] = who_sets.emplace(key, by);
    if (!fresh) node.fail(field, "sets " + key + ", which " + at->second + " sets too; each key may be set by one entry");
  };

  if (root.has("set")) {
    const ConfigNode set = root.child("set");
    for (const std::string& key : set.names()) {
      sweep.fixed.push_back({key, set.yamlText(key)});
      claim(root, "set", key, "set");
    }
  }
  std::set<std::string> columns;
  auto claimColumn = [&](const ConfigNode& node, const std::string& field, const std::string& name) {
    if (!columns.insert(name).second) node.fail(field, "column name '" + name + "' is used twice");
  };
  if (root.has("grid")) {
    for (const ConfigNode& a : root.list("grid")) {
      SweepAxis axis;
      axis.keys = readKeys(a);
      axis.name = columnName(a, axis.keys);
      const bool numeric = std::any_of(axis.keys.begin(), axis.keys.end(), [](const SweptKey& k) { return k.transformed(); });
      axis.values = axisValues(a, numeric);
      for (const SweptKey& k : axis.keys) claim(a, axis.keys.size() == 1 ? "key" : "keys", k.key, "grid axis " + axis.name);
      claimColumn(a, "name", axis.name);
      sweep.grid.push_back(std::move(axis));
    }
  }
  if (root.has("samples")) {
    const ConfigNode s = root.child("samples");
    SweepSampling sampling;
    sampling.method = s.choice("method", {"monte_carlo", "latin_hypercube"}) == "monte_carlo" ? SweepSampling::Method::MonteCarlo
                                                                                             : SweepSampling::Method::LatinHypercube;
    sampling.count = static_cast<std::size_t>(s.integer("count", 1, static_cast<long long>(kMaxSweepPoints)));
    sampling.seed = static_cast<std::uint64_t>(s.integer("seed", 0, (1LL << 62)));
    for (const ConfigNode& p : s.list("parameters")) {
      SampledParameter parameter;
      parameter.keys = readKeys(p);
      parameter.name = columnName(p, parameter.keys);
      parameter.distribution = readDistribution(p);
      for (const SweptKey& k : parameter.keys) claim(p, parameter.keys.size() == 1 ? "key" : "keys", k.key, "sampled parameter " + parameter.name);
      claimColumn(p, "name", parameter.name);
      sampling.parameters.push_back(std::move(parameter));
    }
    sweep.sampling = std::move(sampling);
  }
  if (root.has("variants")) {
    const std::vector<std::string> items = root.textList("variants");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const ControlVariant v = parseControlVariant(items[i], root.where("variants") + ": variants[" + std::to_string(i) + "]");
      for (const ControlVariant& earlier : sweep.variants)
        if (earlier.text() == v.text()) root.fail("variants", v.text() + " is given twice");
      sweep.variants.push_back(v);
    }
    claim(root, "variants", "control.configuration", "variants");
    claim(root, "variants", "power_plant.drive", "variants");
    claimColumn(root, "variants", "variant");
  }
  root.rejectUnknownKeys();
  if (sweep.grid.empty() && !sweep.sampling && sweep.variants.empty())
    throw ConfigError(sweep.file + ": nothing is swept; expected at least one of 'grid', 'samples' and 'variants'");
  double count = 1.0;
  for (const SweepAxis& axis : sweep.grid) count *= static_cast<double>(axis.values.size());
  if (sweep.sampling) count *= static_cast<double>(sweep.sampling->count);
  if (!sweep.variants.empty()) count *= static_cast<double>(sweep.variants.size());
  if (count > static_cast<double>(kMaxSweepPoints))
    throw ConfigError(sweep.file + ": the sweep has " + ConfigNode::numberText(count) + " points; at most " +
                      std::to_string(kMaxSweepPoints) + " are accepted (split it into several sweeps)");
  return sweep;
}

}  // namespace

std::vector<std::string> SweepDefinition::sweptColumns() const {
  std::vector<std::string> columns;
  for (const SweepAxis& axis : grid) columns.push_back(axis.name);
  if (sampling)
    for (const SampledParameter& p : sampling->parameters) columns.push_back(p.name);
  if (!variants.empty()) columns.push_back("variant");
  return columns;
}

std::size_t SweepDefinition::pointCount() const {
  std::size_t count = 1;
  for (const SweepAxis& axis : grid) count *= axis.values.size();
  if (sampling) count *= sampling->count;
  if (!variants.empty()) count *= variants.size();
  return count;
}

SweepDefinition loadSweepDefinition(const std::string& path) { return readSweep(ConfigNode::loadFile(path)); }

SweepDefinition loadSweepDefinitionText(const std::string& text, const std::string& name) {
  return readSweep(ConfigNode::loadText(text, name));
}

std::vector<SweepPoint> expandSweep(const SweepDefinition& sweep) {
  // The sample design, drawn once: [sample][parameter] in (0, 1).
  UnitDesign design;
  if (sweep.sampling) {
    const std::size_t dims = sweep.sampling->parameters.size();
    design = sweep.sampling->method == SweepSampling::Method::MonteCarlo
                 ? monteCarloDesign(sweep.sampling->count, dims, sweep.sampling->seed)
                 : latinHypercubeDesign(sweep.sampling->count, dims, sweep.sampling->seed);
  }
  const std::size_t samples = sweep.sampling ? sweep.sampling->count : 1;
  const std::size_t variants = std::max<std::size_t>(1, sweep.variants.size());
  const std::size_t total = sweep.pointCount();
  const std::size_t width = std::max<std::size_t>(4, std::to_string(total).size());

  std::vector<SweepPoint> points;
  points.reserve(total);
  std::vector<std::size_t> at(sweep.grid.size(), 0);  // the grid position, last axis fastest
  const std::size_t grid_points = total / (samples * variants);
  for (std::size_t g = 0; g < grid_points; ++g) {
    for (std::size_t s = 0; s < samples; ++s) {
      for (std::size_t v = 0; v < variants; ++v) {
        SweepPoint point;
        point.index = points.size();
        const std::string number = std::to_string(point.index + 1);
        point.id = "p" + std::string(width - number.size(), '0') + number;
        point.overrides = sweep.fixed;
        for (std::size_t a = 0; a < sweep.grid.size(); ++a) {
          const SweepAxis& axis = sweep.grid[a];
          const std::string& value = axis.values[at[a]];
          point.swept.emplace_back(axis.name, value);
          for (const SweptKey& key : axis.keys) point.overrides.push_back({key.key, applyKey(key, value)});
        }
        if (sweep.sampling) {
          for (std::size_t d = 0; d < sweep.sampling->parameters.size(); ++d) {
            const SampledParameter& p = sweep.sampling->parameters[d];
            const std::string value = ConfigNode::numberText(p.distribution.quantile(design[s][d]));
            point.swept.emplace_back(p.name, value);
            for (const SweptKey& key : p.keys) point.overrides.push_back({key.key, applyKey(key, value)});
          }
        }
        if (!sweep.variants.empty()) {
          const ControlVariant& variant = sweep.variants[v];
          point.swept.emplace_back("variant", variant.text());
          point.overrides.push_back({"control.configuration", variant.configuration});
          point.overrides.push_back({"power_plant.drive", variant.drive});
        }
        points.push_back(std::move(point));
      }
    }
    for (std::size_t a = sweep.grid.size(); a-- > 0;) {  // odometer: the last axis turns fastest
      if (++at[a] < sweep.grid[a].values.size()) break;
      at[a] = 0;
    }
  }
  return points;
}

}  // namespace locosim
