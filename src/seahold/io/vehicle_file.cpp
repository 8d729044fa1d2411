#include "seahold/io/vehicle_file.hpp"

#include "seahold/io/scenario.hpp"

#include <cmath>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "seahold/core/error.hpp"
#include "seahold/io/yaml_file.hpp"

namespace seahold::io {

namespace {

using vehicle::SixDofParams;
using vehicle::SurgeSwayParams;

class Reader {
 public:
  Reader(std::string file, YAML::Node root) : file_(std::move(file)), root_(std::move(root)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& expected) const {
    throw InputError(file_, key, value, expected);
  }

  static std::string text(const YAML::Node& n) { return describeNode(n); }

  void allowOnly(const std::set<std::string>& keys) const {
    for (const auto& kv : root_) {
      if (!kv.first.IsScalar()) fail(text(kv.first), text(kv.second), "a plain key name (not a list or a map)");
      const std::string key = kv.first.Scalar();
      if (!keys.count(key)) {
        std::string list;
        for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
        fail(key, text(kv.second), "one of the keys " + list);
      }
    }
  }

  bool has(const std::string& key) const { return static_cast<bool>(root_[key]); }

  YAML::Node required(const std::string& key) const {
    const YAML::Node n = root_[key];
    if (!n) fail(key, "", "a value (the key is required)");
    return n;
  }

  std::string string(const std::string& key, bool is_required) const {
    const YAML::Node n = root_[key];
    if (!n) {
      if (is_required) fail(key, "", "a value (the key is required)");
      return {};
    }
    if (!n.IsScalar()) fail(key, text(n), "a string");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& key) const { return finiteNumber(n, file_, key); }

  double number(const std::string& key) const { return number(required(key), key); }

  // A rows x cols matrix written as a list of rows; a vector (rows == 1) as a flat list.
  template <int Rows, int Cols>
  Eigen::Matrix<double, Rows, Cols> matrix(const std::string& key, bool is_required) const {
    Eigen::Matrix<double, Rows, Cols> A = Eigen::Matrix<double, Rows, Cols>::Zero();
    const YAML::Node n = root_[key];
    if (!n) {
      if (is_required) fail(key, "", "a value (the key is required)");
      return A;
    }
    const std::string shape = std::to_string(Rows) + " rows of " + std::to_string(Cols) + " numbers";
    if (!n.IsSequence() || n.size() != Rows) fail(key, text(n), "a list of " + shape);
    for (int i = 0; i < Rows; ++i) {
      const YAML::Node row = n[i];
      const std::string row_key = key + "[" + std::to_string(i) + "]";
      if (!row.IsSequence() || row.size() != Cols) fail(row_key, text(row), "a list of " + std::to_string(Cols) + " numbers (" + shape + ")");
      for (int j = 0; j < Cols; ++j) A(i, j) = number(row[j], row_key + "[" + std::to_string(j) + "]");
    }
    return A;
  }

  Vec6 vector6(const std::string& key) const {
    const YAML::Node n = required(key);
    if (!n.IsSequence() || n.size() != 6) fail(key, text(n), "a list of 6 numbers");
    Vec6 v;
    for (int i = 0; i < 6; ++i) v[i] = number(n[i], key + "[" + std::to_string(i) + "]");
    return v;
  }

  void check(const std::optional<vehicle::ParameterProblem>& problem) const {
    if (problem) fail(problem->key, problem->value, problem->expected);
  }

 private:
  std::string file_;
  YAML::Node root_;
};

SixDofParams readSixDof(const Reader& in) {
  in.allowOnly({"model", "name", "description", "M", "B0", "B_sign_u", "D", "E0", "E_u", "E_v", "E_r",
                "F0", "F_u", "F_v", "F_r", "W", "B", "H", "sign_velocity", "sign_smoothing_mps"});
  SixDofParams p;
  p.M = in.matrix<6, 6>("M", true);
  p.B0 = in.matrix<6, 6>("B0", true);
  p.B_sign_u = in.matrix<6, 6>("B_sign_u", false);
  p.D = in.vector6("D");
  p.E0 = in.matrix<6, 4>("E0", true);
  p.E_u = in.matrix<6, 4>("E_u", false);
  p.E_v = in.matrix<6, 4>("E_v", false);
  p.E_r = in.matrix<6, 4>("E_r", false);
  p.F0 = in.matrix<6, 4>("F0", true);
  p.F_u = in.matrix<6, 4>("F_u", false);
  p.F_v = in.matrix<6, 4>("F_v", false);
  p.F_r = in.matrix<6, 4>("F_r", false);
  p.W = in.number("W");
  p.B = in.number("B");
  p.H = in.number("H");
  const std::string sign = in.string("sign_velocity", false);
  if (sign == "relative") p.sign_velocity = vehicle::SignVelocity::Relative;
  else if (!sign.empty() && sign != "absolute") in.fail("sign_velocity", sign, "absolute or relative");
  if (in.has("sign_smoothing_mps")) p.sign_smoothing_mps = in.number("sign_smoothing_mps");
  in.check(p.validate());  // names entries from 0 as M[i][j], like the reader
  return p;
}

SurgeSwayParams readSurgeSway(const Reader& in) {
  in.allowOnly({"model", "name", "description", "M11", "M22", "B11", "B22", "D_u", "D_v", "a1", "a2", "a3"});
  SurgeSwayParams p;
  p.M11 = in.number("M11");
  p.M22 = in.number("M22");
  p.B11 = in.number("B11");
  p.B22 = in.number("B22");
  p.D_u = in.number("D_u");
  p.D_v = in.number("D_v");
  p.a1 = in.number("a1");
  p.a2 = in.number("a2");
  p.a3 = in.number("a3");
  in.check(p.validate());
  return p;
}

}  // namespace

vehicle::VehicleDescription readVehicleFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YAML::Node root = loadYamlFile(path);
  const Reader in(file, root);
  vehicle::VehicleDescription d;
  const std::string model = in.string("model", true);
  d.name = in.string("name", true);
  d.description = in.string("description", false);
  if (model == "six_dof") {
    d.params = readSixDof(in);
  } else if (model == "surge_sway") {
    d.params = readSurgeSway(in);
  } else {
    in.fail("model", model, "six_dof or surge_sway");
  }
  return d;
}

std::unique_ptr<vehicle::VehicleModel> loadScenarioVehicle(const Scenario& sc) {
  vehicle::VehicleDescription d = readVehicleFile(sc.vehicle_file);
  if (auto* p = std::get_if<vehicle::SixDofParams>(&d.params)) {
    if (sc.sign_velocity) p->sign_velocity = *sc.sign_velocity;
    if (sc.sign_smoothing_mps) p->sign_smoothing_mps = *sc.sign_smoothing_mps;
  }
  return vehicle::makeVehicleModel(d);
}

std::unique_ptr<vehicle::VehicleModel> loadVehicleFile(const std::filesystem::path& path) {
  return vehicle::makeVehicleModel(readVehicleFile(path));
}

}  // namespace seahold::io
