#include "core/sweep/sweep_grid.h"

#include <cmath>
#include <sstream>

#include "core/human/population.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {
namespace {

std::vector<std::string> splitOn(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::stringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

// lin:A:B:N and log:A:B:N; `spec` names the option in messages
std::vector<std::string> spacedValues(const std::string& kind, const std::string& range,
                                      const std::string& spec) {
  const std::vector<std::string> parts = splitOn(range, ':');
  const std::string form = "--grid " + quotedForMessage(spec, 80) + ": expected KEY=" + kind +
                           ":A:B:N with numbers A, B and a count N >= 1";
  if (parts.size() != 3) throw SweepError(form);
  const auto a = parseDouble(parts[0]), b = parseDouble(parts[1]);
  const auto n = parseInt(parts[2]);
  if (!a || !b || !n || !std::isfinite(*a) || !std::isfinite(*b) || *n < 1 || *n > 100000)
    throw SweepError(form);
  if (kind == "log" && (*a <= 0 || *b <= 0))
    throw SweepError("--grid " + quotedForMessage(spec, 80) + ": log spacing needs A, B > 0");
  std::vector<std::string> values;
  for (std::int64_t i = 0; i < *n; ++i) {
    const double f = *n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(*n - 1);
    double v = kind == "lin"
                   ? *a + (*b - *a) * f
                   : std::pow(10.0, std::log10(*a) + (std::log10(*b) - std::log10(*a)) * f);
    if (i == *n - 1) v = *b;  // the end exactly as given, not A plus rounding
    if (i == 0) v = *a;
    values.push_back(formatDouble(v));
  }
  return values;
}

}  // namespace

void applyGridValue(Parameters& params, const std::string& key, const std::string& value) {
  if (key == kPopulationKey) return;  // the participants' population, not a run parameter
  try {
    params.set(key, value);
  } catch (const ParameterError& e) {
    throw SweepError(std::string(e.what()));
  }
}

void checkGridValue(const Parameters& base, const std::string& key, const std::string& value) {
  if (key == kPopulationKey) {
    try {
      human::loadPopulation(value);
    } catch (const human::PopulationError& e) {
      throw SweepError("--grid population=" + quotedForMessage(value) + ": " + e.what());
    }
    return;
  }
  Parameters p = base;
  applyGridValue(p, key, value);
  const std::vector<std::string> problems = p.validate();
  if (!problems.empty())
    throw SweepError("--grid " + key + "=" + quotedForMessage(value) + ": invalid parameter " +
                     problems.front());
}

GridAxis parseGridAxis(const std::string& spec, const Parameters& base) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw SweepError("--grid expects KEY=V1,V2,... or KEY=lin:A:B:N or KEY=log:A:B:N, not " +
                     quotedForMessage(spec, 80));
  GridAxis axis;
  axis.key = spec.substr(0, eq);
  const std::string rest = spec.substr(eq + 1);
  if (rest.rfind("lin:", 0) == 0 || rest.rfind("log:", 0) == 0) {
    axis.values = spacedValues(rest.substr(0, 3), rest.substr(4), spec);
  } else {
    axis.values = splitOn(rest, ',');
    for (const std::string& v : axis.values)
      if (v.empty())
        throw SweepError("--grid " + quotedForMessage(spec, 80) + " has an empty value");
  }
  for (std::size_t i = 0; i < axis.values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (axis.values[i] == axis.values[j])
        throw SweepError("--grid " + axis.key + " lists " + quotedForMessage(axis.values[i]) +
                         " twice");
  for (const std::string& v : axis.values) checkGridValue(base, axis.key, v);
  return axis;
}

}  // namespace acrl
