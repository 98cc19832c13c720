#include "app/cli/arguments.h"

#include <cmath>

#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl::cli {

std::string Arguments::value(const std::string& name, const std::string& fallback) const {
  const auto it = m_values.find(name);
  return it == m_values.end() || it->second.empty() ? fallback : it->second.back();
}

std::vector<std::string> Arguments::values(const std::string& name) const {
  const auto it = m_values.find(name);
  return it == m_values.end() ? std::vector<std::string>{} : it->second;
}

long long Arguments::integer(const std::string& name, long long fallback, long long lo,
                             long long hi) const {
  if (!has(name)) return fallback;
  const auto v = parseInt(value(name));
  if (!v || *v < lo || *v > hi)
    throw UsageError("--" + name + " must be a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", not " + quotedForMessage(value(name)));
  return *v;
}

double Arguments::number(const std::string& name, double fallback, double lo, double hi) const {
  if (!has(name)) return fallback;
  const auto v = parseDouble(value(name));
  if (!v || !std::isfinite(*v) || *v < lo || *v > hi)
    throw UsageError("--" + name + " must be a finite number from " + formatDouble(lo) + " to " +
                     formatDouble(hi) + ", not " + quotedForMessage(value(name)));
  return *v;
}

ArgumentParser::ArgumentParser(std::string usage, std::string description)
    : m_usage(std::move(usage)), m_description(std::move(description)) {
  option({"help", "", "show this help and exit"});
}

ArgumentParser& ArgumentParser::option(OptionSpec spec) {
  m_options.push_back(std::move(spec));
  return *this;
}

Arguments ArgumentParser::parse(const std::vector<std::string>& args, bool allowPositional) const {
  Arguments out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      if (!allowPositional) throw UsageError("unexpected argument " + quotedForMessage(arg));
      out.m_positional.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::string value;
    bool inlineValue = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inlineValue = true;
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& o : m_options)
      if (o.name == name) spec = &o;
    if (!spec) {  // shown as typed unless it holds a byte a terminal would act on
      const std::string quoted = quotedForMessage(name);
      throw UsageError("unknown option --" + (quoted == "\"" + name + "\"" ? name : quoted));
    }
    if (spec->valueName.empty()) {
      if (inlineValue) throw UsageError("--" + name + " takes no value");
    } else if (!inlineValue) {
      if (i + 1 >= args.size())
        throw UsageError("--" + name + " needs a value (" + spec->valueName + ")");
      value = args[++i];
    }
    if (out.has(name) && !spec->repeatable) throw UsageError("--" + name + " given twice");
    out.m_values[name].push_back(value);
  }
  return out;
}

std::string ArgumentParser::help() const {
  std::string out = "Usage: " + m_usage + "\n\n" + m_description + "\n\nOptions:\n";
  for (const OptionSpec& o : m_options) {
    std::string left = "  --" + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
    if (left.size() < 28)
      left.resize(28, ' ');
    else
      left += "\n" + std::string(28, ' ');
    std::string help = o.help + (o.repeatable ? " (repeatable)" : "");
    for (std::size_t at = help.find('\n'); at != std::string::npos; at = help.find('\n', at + 1))
      help.insert(at + 1, 28, ' ');  // a help of several lines stays in its column
    out += left + help + "\n";
  }
  return out;
}

}  // namespace acrl::cli
