#include "froude/setup/yaml_fields.hpp"

#include <fmt/format.h>

#include "froude/io/input_error.hpp"

namespace froude {

YamlFields::YamlFields(const YAML::Node& node, std::string path, std::string file)
    : node_(node), path_(std::move(path)), file_(std::move(file)) {
  if (!node_.IsMap()) {
    const std::string where = path_.empty() ? "the top level" : fmt::format("key '{}'", path_);
    throw InputError(fmt::format("{}: {}: expected a map of keys", file_, where));
  }
}

std::string YamlFields::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlFields::fail(const std::string& key, const std::string& expected) const {
  std::string got;
  const YAML::Node v = node_[key];
  if (v && v.IsScalar()) got = fmt::format(", got '{}'", v.Scalar());
  else if (v && v.IsSequence()) got = ", got a list";
  else if (v && v.IsMap()) got = ", got a map";
  throw InputError(fmt::format("{}: key '{}': expected {}{}", file_, key_path(key), expected, got));
}

bool YamlFields::has(const std::string& key) const { return bool(node_[key]); }

YAML::Node YamlFields::get(const std::string& key) {
  used_.insert(key);
  return node_[key];
}

double YamlFields::number(const std::string& key, double fallback) {
  const YAML::Node v = get(key);
  if (!v) return fallback;
  if (!v.IsScalar()) fail(key, "a number");
  try {
    return v.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "a number");
  }
}

double YamlFields::required_number(const std::string& key) {
  if (!has(key)) fail(key, "a number (this key is required)");
  return number(key, 0);
}

double YamlFields::positive(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  if (!(v > 0)) fail(key, "a positive number");
  return v;
}

double YamlFields::non_negative(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  if (!(v >= 0)) fail(key, "a number >= 0");
  return v;
}

int YamlFields::integer(const std::string& key, int fallback, int min_value) {
  const YAML::Node v = get(key);
  if (!v) return fallback;
  int out = 0;
  try {
    if (!v.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    out = v.as<int>();
  } catch (const YAML::Exception&) {
    fail(key, fmt::format("an integer >= {}", min_value));
  }
  if (out < min_value) fail(key, fmt::format("an integer >= {}", min_value));
  return out;
}

bool YamlFields::boolean(const std::string& key, bool fallback) {
  const YAML::Node v = get(key);
  if (!v) return fallback;
  try {
    if (!v.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    return v.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "true or false");
  }
}

std::string YamlFields::text(const std::string& key, const std::string& fallback) {
  const YAML::Node v = get(key);
  if (!v) return fallback;
  if (!v.IsScalar()) fail(key, "a string");
  return v.Scalar();
}

std::string YamlFields::required_text(const std::string& key) {
  if (!has(key)) fail(key, "a string (this key is required)");
  return text(key, "");
}

std::string YamlFields::file_name(const std::string& key) {
  const std::string name = required_text(key);
  if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") != std::string::npos)
    fail(key, "a name of letters, digits, '_', '-' or '.'");
  return name;
}

std::string YamlFields::unique_name(std::set<std::string>& taken, const std::string& among) {
  const std::string name = file_name("name");
  if (!taken.insert(name).second) fail("name", fmt::format("a name not used by another {}", among));
  return name;
}

std::string YamlFields::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) {
  const std::string v = text(key, fallback);
  for (const auto& c : choices)
    if (v == c) return v;
  fail(key, fmt::format("one of {}", fmt::join(choices, ", ")));
}

std::vector<double> YamlFields::numbers(const std::string& key, std::size_t size) {
  const YAML::Node v = get(key);
  const std::string expected = fmt::format("a list of {} numbers", size);
  if (!v || !v.IsSequence() || v.size() != size) fail(key, expected);
  std::vector<double> out;
  try {
    for (const auto& e : v) {
      if (!e.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
      out.push_back(e.as<double>());
    }
  } catch (const YAML::Exception&) {
    fail(key, expected);
  }
  return out;
}

std::vector<std::string> YamlFields::texts(const std::string& key) {
  const YAML::Node v = get(key);
  if (!v || !v.IsSequence()) fail(key, "a list of names");
  std::vector<std::string> out;
  for (const auto& e : v) {
    if (!e.IsScalar()) fail(key, "a list of names");
    out.push_back(e.Scalar());
  }
  return out;
}

YAML::Node YamlFields::child(const std::string& key) { return get(key); }

void YamlFields::reject_unknown() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!used_.count(k))
      throw InputError(fmt::format("{}: unknown key '{}'", file_, key_path(k)));
  }
}

void read_point(YamlFields& f, const std::string& key, int dim, double out[3]) {
  const auto v = f.numbers(key, std::size_t(dim));
  out[0] = v[0];
  out[1] = dim == 3 ? v[1] : 0.0;
  out[2] = v[std::size_t(dim) - 1];
}

} // namespace froude
