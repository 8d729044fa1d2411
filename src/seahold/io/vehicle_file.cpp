#include "seahold/io/vehicle_file.hpp"

#include "seahold/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <map>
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
  /// prefix: the key path of root within the file ("thrusters[2]."), prepended to every key.
  Reader(std::string file, YAML::Node root, std::string prefix = "")
      : file_(std::move(file)), root_(std::move(root)), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& expected) const {
    throw InputError(file_, prefix_ + key, value, expected);
  }

  /// A reader of the map at key (required), its keys prefixed by key + ".".
  Reader sub(const std::string& key) const {
    const YAML::Node n = required(key);
    if (!n.IsMap()) fail(key, text(n), "a map");
    return Reader(file_, n, prefix_ + key + ".");
  }
  /// A reader of the map n found at key (a list entry "thrusters[2]").
  Reader sub(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(key, text(n), "a map");
    return Reader(file_, n, prefix_ + key + ".");
  }
  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }
  double number(const YAML::Node& n, const std::string& key) const { return finiteNumber(n, file_, prefix_ + key); }

  /// A list of numbers at key (required), of length n (any length >= 1 when n < 0).
  std::vector<double> numbers(const std::string& key, int n = -1) const {
    const YAML::Node v = required(key);
    if (!v.IsSequence() || v.size() == 0 || (n >= 0 && v.size() != static_cast<std::size_t>(n)))
      fail(key, text(v), n >= 0 ? "a list of " + std::to_string(n) + " numbers" : "a non-empty list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }
  Vec3 vector3(const std::string& key) const {
    const auto v = numbers(key, 3);
    return Vec3(v[0], v[1], v[2]);
  }
  /// An n x n matrix written as n rows of n numbers, or as n numbers (its diagonal).
  template <int N>
  Eigen::Matrix<double, N, N> squareOrDiagonal(const std::string& key) const {
    const YAML::Node v = required(key);
    if (v.IsSequence() && v.size() == N && v[0].IsScalar()) {
      Eigen::Matrix<double, N, 1> d;
      const auto list = numbers(key, N);
      for (int i = 0; i < N; ++i) d[i] = list[static_cast<std::size_t>(i)];
      return d.asDiagonal();
    }
    if (!v.IsSequence() || v.size() != N)
      fail(key, text(v), std::to_string(N) + " numbers (a diagonal) or " + std::to_string(N) + " rows of " + std::to_string(N) + " numbers");
    return matrix<N, N>(key, true);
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
  std::string prefix_;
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

vehicle::ThrustCurve readCurveTable(const Reader& in, const std::string& key) {
  const YAML::Node t = in.required(key);
  if (!t.IsSequence()) in.fail(key, Reader::text(t), "a list of [command, thrust_N] pairs");
  vehicle::ThrustCurve c;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string row = key + "[" + std::to_string(i) + "]";
    if (!t[i].IsSequence() || t[i].size() != 2) in.fail(row, Reader::text(t[i]), "a [command, thrust_N] pair");
    c.command.push_back(in.number(t[i][0], row + "[0]"));
    c.thrust_N.push_back(in.number(t[i][1], row + "[1]"));
  }
  return c;
}

// One entry of thruster_curves: a table, an odd polynomial sampled into a table, or a curve file.
vehicle::ThrustCurve readCurve(const Reader& in, const std::filesystem::path& dir) {
  const int forms = in.has("table") + in.has("odd_polynomial") + in.has("file");
  if (forms != 1) in.fail("table", "", "exactly one of table, odd_polynomial or file");
  vehicle::ThrustCurve c;
  if (in.has("file")) {
    in.allowOnly({"file"});
    c = readThrustCurveFile(dir / in.string("file", true));
    return c;  // checked by its own reader
  }
  if (in.has("table")) {
    in.allowOnly({"table"});
    c = readCurveTable(in, "table");
  } else {
    in.allowOnly({"odd_polynomial", "command_range", "samples"});
    const auto a = in.numbers("odd_polynomial");
    const auto range = in.numbers("command_range", 2);
    if (!(range[1] > range[0])) in.fail("command_range", Reader::text(in.required("command_range")), "[lowest, highest] command, lowest < highest");
    const double n = in.number("samples");
    if (!(n >= 2 && n <= 10000 && n == std::floor(n))) in.fail("samples", Reader::text(in.required("samples")), "a whole number of samples in [2, 10000]");
    c = vehicle::sampleOddPolynomial(a, range[0], range[1], static_cast<int>(n));
  }
  if (auto p = c.validate("")) {
    // validate() keys start with ".command[i]" etc. under an empty prefix: name the form's key.
    const std::string form = in.has("table") ? "table" : "odd_polynomial";
    in.fail(form + p->key, p->value, p->expected);
  }
  return c;
}

vehicle::FossenParams readFossen(const Reader& in, const std::filesystem::path& dir) {
  in.allowOnly({"model", "name", "description", "mass_kg", "volume_m3", "rho_kgpm3", "g_mps2", "inertia_kgm2", "r_G_m",
                "r_B_m", "added_mass", "linear_damping", "quadratic_damping", "thruster_curves", "thrusters",
                "underactuated"});
  vehicle::FossenParams p;
  p.mass_kg = in.number("mass_kg");
  const double g = in.number("g_mps2"), rho = in.number("rho_kgpm3"), V = in.number("volume_m3");
  p.W = p.mass_kg * g;  // Fossen (4.2)
  p.B = rho * g * V;
  p.inertia_kgm2 = in.squareOrDiagonal<3>("inertia_kgm2");
  p.r_G_m = in.vector3("r_G_m");
  p.r_B_m = in.vector3("r_B_m");
  p.added_mass = in.squareOrDiagonal<6>("added_mass");
  p.linear_damping = in.vector6("linear_damping");
  p.quadratic_damping = in.vector6("quadratic_damping");

  const Reader curves = in.sub("thruster_curves");
  std::map<std::string, vehicle::ThrustCurve> by_name;
  for (const auto& kv : curves.root()) {
    const std::string name = kv.first.Scalar();
    by_name[name] = readCurve(curves.sub(name), dir);
  }
  const YAML::Node list = in.required("thrusters");
  if (!list.IsSequence() || list.size() == 0) in.fail("thrusters", Reader::text(list), "a non-empty list of thrusters");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Reader t = in.sub(list[i], "thrusters[" + std::to_string(i) + "]");
    t.allowOnly({"name", "position_m", "direction", "curve", "time_constant_s"});
    vehicle::Thruster th;
    th.name = t.string("name", true);
    th.position_m = t.vector3("position_m");
    const Vec3 d = t.vector3("direction");
    if (!(d.norm() > 1e-9)) t.fail("direction", Reader::text(t.required("direction")), "a direction of non-zero length");
    th.direction = d.normalized();
    const std::string curve = t.string("curve", true);
    const auto it = by_name.find(curve);
    if (it == by_name.end()) {
      std::string known;
      for (const auto& [k, v] : by_name) known += (known.empty() ? "" : ", ") + k;
      t.fail("curve", curve, "one of the thruster_curves: " + known + " (one curve per thruster)");
    }
    th.curve = it->second;
    if (t.has("time_constant_s")) th.time_constant_s = t.number("time_constant_s");
    p.thrusters.thrusters.push_back(std::move(th));
  }
  if (in.has("underactuated")) {
    const YAML::Node u = in.required("underactuated");
    if (!u.IsSequence()) in.fail("underactuated", Reader::text(u), "a list of d.o.f. names (surge sway heave roll pitch yaw)");
    const auto& dofs = vehicle::dofNames();
    for (std::size_t i = 0; i < u.size(); ++i) {
      const std::string key = "underactuated[" + std::to_string(i) + "]";
      const auto it = u[i].IsScalar() ? std::find(dofs.begin(), dofs.end(), u[i].Scalar()) : dofs.end();
      if (it == dofs.end()) in.fail(key, Reader::text(u[i]), "one of surge, sway, heave, roll, pitch, yaw");
      p.thrusters.underactuated.push_back(static_cast<int>(it - dofs.begin()));
    }
  }
  in.check(p.validate());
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
  } else if (model == "fossen") {
    d.params = readFossen(in, path.parent_path());
  } else {
    in.fail("model", model, "six_dof, surge_sway or fossen");
  }
  return d;
}

vehicle::ThrustCurve readThrustCurveFile(const std::filesystem::path& path) {
  const Reader in(path.string(), loadYamlFile(path));
  in.allowOnly({"name", "description", "command_unit", "table"});
  in.string("name", true);
  vehicle::ThrustCurve c = readCurveTable(in, "table");
  if (auto p = c.validate("table")) in.fail(p->key, p->value, p->expected);
  return c;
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
