#include "seahold/io/vehicle_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "angus_fixture.hpp"
#include "seahold/core/error.hpp"

namespace seahold::io {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class VehicleFileTest : public ::testing::Test {
 protected:
  fs::path write(const std::string& text) {
    const fs::path p = fs::temp_directory_path() /
                       ("seahold_vehicle_file_test_" + std::to_string(::getpid()) + "_" + std::to_string(n_++) + ".yaml");
    std::ofstream(p) << text;
    files_.push_back(p);
    return p;
  }
  void TearDown() override {
    for (const auto& p : files_) fs::remove(p);
  }
  // The shipped ANGUS file with one line's value replaced, or a line added.
  std::string angusWith(const std::string& pattern, const std::string& replacement) {
    return std::regex_replace(readText(vehicle::test::vehicleDataFile("angus003")), std::regex(pattern), replacement,
                              std::regex_constants::format_first_only);
  }
  // The shipped BlueROV2 Heavy file with one match replaced.
  std::string bluerovWith(const std::string& pattern, const std::string& replacement) {
    return std::regex_replace(readText(vehicle::test::vehicleDataFile("bluerov2-heavy")), std::regex(pattern),
                              replacement, std::regex_constants::format_first_only);
  }
  void expectRefused(const std::string& text, const std::string& key) {
    const fs::path p = write(text);
    try {
      readVehicleFile(p);
      ADD_FAILURE() << "accepted a file with a bad " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_EQ(e.file(), p.string());
      EXPECT_FALSE(e.expected().empty());
    }
  }
  std::vector<fs::path> files_;
  int n_ = 0;
};

TEST_F(VehicleFileTest, LoadsTheShippedAngusFiles) {
  const auto six = readVehicleFile(vehicle::test::vehicleDataFile("angus003"));
  EXPECT_EQ(six.name, "ANGUS 003");
  const auto& p = std::get<vehicle::SixDofParams>(six.params);
  EXPECT_DOUBLE_EQ(p.M(3, 1), -30.0);
  EXPECT_DOUBLE_EQ(p.B_sign_u(2, 0), 30.0);
  EXPECT_DOUBLE_EQ(p.F_u(0, 3), -340.0);
  EXPECT_DOUBLE_EQ(p.D[4], 1.1);
  const auto model = loadVehicleFile(vehicle::test::vehicleDataFile("angus003"));
  EXPECT_EQ(model->kind(), "six_dof");
  EXPECT_EQ(model->name(), "ANGUS 003");
  const auto reduced = loadVehicleFile(vehicle::test::vehicleDataFile("angus003-reduced"));
  EXPECT_EQ(reduced->kind(), "surge_sway");
}

TEST_F(VehicleFileTest, OptionalVelocityTermsDefaultToZero) {
  std::string text = angusWith("E_u:\\n(  - \\[.*\\]\\n){6}", "");
  const auto d = readVehicleFile(write(text));
  EXPECT_TRUE(std::get<vehicle::SixDofParams>(d.params).E_u.isZero());
}

TEST_F(VehicleFileTest, RefusesMalformedFilesNamingTheKey) {
  expectRefused(angusWith("W: 6027", "W: -6027"), "W");
  expectRefused(angusWith("B: 6031", "B: -1"), "B");
  expectRefused(angusWith("H: 0.165", "H: .nan"), "H");
  expectRefused(angusWith("H: 0.165", "H: tall"), "H");
  expectRefused(angusWith("  - \\[1800,", "  - [-1800,"), "M[0][0]");
  expectRefused(angusWith("  - \\[1800,    0,    0,   0,   50,   0\\]\\n", ""), "M");  // 5 rows
  expectRefused(angusWith("  - \\[1800,    0,    0,   0,   50,   0\\]", "  - [1800, 0, 0, 0, 50]"), "M[0]");
  expectRefused(angusWith("D: \\[0.6,", "D: [.inf,"), "D[0]");
  expectRefused(angusWith("D: \\[0.6, 0.6, 0.4, 1.2, 1.1, 0.6\\]", "D: [0.6, 0.6]"), "D");
  expectRefused(angusWith("D: \\[0.6, 0.6, 0.4, 1.2, 1.1, 0.6\\]", "D: 0.6"), "D");
  expectRefused(angusWith("model: six_dof", "model: six_dof\nthrusters: 7"), "thrusters");
  expectRefused(angusWith("model: six_dof", "model: submarine"), "model");
  expectRefused(angusWith("model: six_dof\\n", ""), "model");
  expectRefused(angusWith("W: 6027\\n", ""), "W");
  expectRefused(angusWith("name: ANGUS 003", "name: [ANGUS, 003]"), "name");
  // The surge/sway keys do not belong to a six-d.o.f. file.
  expectRefused(angusWith("model: six_dof", "model: six_dof\nM11: 1800"), "M11");
  expectRefused("model: surge_sway\nname: x\nM11: 1800\nM22: 2200\nB11: -350\nB22: -680\nD_u: 0.6\n"
                "D_v: 0.6\na1: 500\na2: 200\n",
                "a3");
  expectRefused("model: surge_sway\nname: x\nM11: 0\nM22: 2200\nB11: -350\nB22: -680\nD_u: 0.6\n"
                "D_v: 0.6\na1: 500\na2: 200\na3: 250\n",
                "M11");
}

TEST_F(VehicleFileTest, LoadsAFossenFileAndRefusesItsBadInputs) {
  EXPECT_NO_THROW(readVehicleFile(write(bluerovWith("x^", ""))));
  // A thruster direction of zero length.
  expectRefused(bluerovWith("direction: \\[0, 0, -1\\]", "direction: [0, 0, 0]"), "thrusters[4].direction");
  // The optional first-order lag: read per thruster, in [0, 10] s.
  const auto lagged = readVehicleFile(write(bluerovWith("curve: t200_fit\\}", "curve: t200_fit, time_constant_s: 0.1}")));
  const auto& lagged_thrusters = std::get<vehicle::FossenParams>(lagged.params).thrusters.thrusters;
  EXPECT_DOUBLE_EQ(lagged_thrusters[0].time_constant_s, 0.1);
  EXPECT_DOUBLE_EQ(lagged_thrusters[7].time_constant_s, 0.0);  // absent: none
  expectRefused(bluerovWith("curve: t200_fit\\}", "curve: t200_fit, time_constant_s: -0.1}"), "thrusters[0].time_constant_s");
  expectRefused(bluerovWith("curve: t200_fit\\}", "curve: t200_fit, time_constant_s: .nan}"), "thrusters[0].time_constant_s");
  // The paper's polynomial over [-1, 1] is not monotonic (F'(V) = 0 at |V| = 0.9717).
  expectRefused(bluerovWith("command_range: \\[-0.97, 0.97\\]", "command_range: [-1, 1]"),
                "thruster_curves.t200_fit.odd_polynomial.thrust[1]");
  expectRefused(bluerovWith("thruster_curves:\\n", "thruster_curves:\n  bad: {table: [[-1, -30], [0, 0], [0.5, 20], [1, 10]]}\n"),
                "thruster_curves.bad.table.thrust[3]");
  expectRefused(bluerovWith("thruster_curves:\\n", "thruster_curves:\n  bad: {table: [[-1, -30], [0, 0], [0, 20], [1, 30]]}\n"),
                "thruster_curves.bad.table.command[2]");
  // Without the vertical thrusters heave, roll and pitch cannot be produced: refused, unless declared.
  std::string horizontal = bluerovWith("  - \\{name: vert_front_left.*\\n", "");
  for (const char* v : {"vert_rear_left", "vert_front_right", "vert_rear_right"})
    horizontal = std::regex_replace(horizontal, std::regex(std::string("  - \\{name: ") + v + ".*\\n"), "");
  expectRefused(horizontal, "thrusters");
  const std::string curve_file = (vehicle::test::vehicleDataFile("bluerov2-heavy").parent_path().parent_path() /
                                  "thrusters" / "t200-14v.yaml").string();
  EXPECT_NO_THROW(readVehicleFile(write(bluerovWith("thruster_curves:\\n", "thruster_curves:\n  t200_14v: {file: " + curve_file + "}\n"))));
  EXPECT_THROW(readVehicleFile(write(bluerovWith("thruster_curves:\\n", "thruster_curves:\n  t200_14v: {file: /nonexistent.yaml}\n"))), InputError);
  EXPECT_NO_THROW(readVehicleFile(write(horizontal + "underactuated: [heave, roll, pitch]\n")));
  expectRefused(horizontal + "underactuated: [heave, roll]\n", "thrusters");
  expectRefused(horizontal + "underactuated: [heave, roll, tilt]\n", "underactuated[2]");
  // A mass matrix that is not positive definite.
  expectRefused(bluerovWith("added_mass: \\[6.36,", "added_mass: [-20,"), "added_mass");
  // A thruster naming a curve that is not there, and a curve given twice over.
  expectRefused(bluerovWith("curve: t200_fit\\}", "curve: t300}"), "thrusters[0].curve");
  expectRefused(bluerovWith("    samples: 195", "    samples: 195\n    table: [[0, 0], [1, 1]]"),
                "thruster_curves.t200_fit.table");
  expectRefused(bluerovWith("mass_kg: 13.5", "mass_kg: 0"), "mass_kg");
  expectRefused(bluerovWith("linear_damping: \\[13.7,", "linear_damping: [-13.7,"), "linear_damping[0]");
}

// The README's example: another vehicle is another file (six thrusters, no pitch).
TEST_F(VehicleFileTest, AThirdVehicleIsADataFile) {
  const std::string six =
      "model: fossen\nname: BlueROV2\nmass_kg: 11.5\nvolume_m3: 0.0115\nrho_kgpm3: 1000\ng_mps2: 9.82\n"
      "inertia_kgm2: [0.21, 0.245, 0.245]\nr_G_m: [0, 0, 0]\nr_B_m: [0, 0, -0.02]\n"
      "added_mass: [5.5, 12.7, 14.57, 0.12, 0.12, 0.12]\nlinear_damping: [4.03, 6.22, 5.18, 0.07, 0.07, 0.07]\n"
      "quadratic_damping: [18.18, 21.66, 36.99, 1.55, 1.55, 1.55]\nthruster_curves:\n"
      "  t200: {odd_polynomial: [8.9, 176.0, -404.1, 389.9, -140.3], command_range: [-0.97, 0.97], samples: 195}\n"
      "thrusters:\n"
      "  - {name: front_right, position_m: [ 0.156,  0.111, 0], direction: [1, -1, 0], curve: t200}\n"
      "  - {name: front_left,  position_m: [ 0.156, -0.111, 0], direction: [1,  1, 0], curve: t200}\n"
      "  - {name: rear_right,  position_m: [-0.156,  0.111, 0], direction: [-1, -1, 0], curve: t200}\n"
      "  - {name: rear_left,   position_m: [-0.156, -0.111, 0], direction: [-1,  1, 0], curve: t200}\n"
      "  - {name: vert_right,  position_m: [0,  0.111, 0], direction: [0, 0, -1], curve: t200}\n"
      "  - {name: vert_left,   position_m: [0, -0.111, 0], direction: [0, 0, -1], curve: t200}\n";
  const auto d = readVehicleFile(write(six + "underactuated: [pitch]\n"));
  const auto& p = std::get<vehicle::FossenParams>(d.params);
  EXPECT_EQ(p.thrusters.size(), 6);
  EXPECT_NEAR(p.thrusters.thrusters[0].direction.norm(), 1.0, 1e-15);  // normalised on reading
  expectRefused(six, "thrusters");  // pitch is not declared
}

TEST_F(VehicleFileTest, RefusesMissingFilesAndInvalidYaml) {
  EXPECT_THROW(readVehicleFile("/nonexistent/vehicle.yaml"), InputError);
  EXPECT_THROW(readVehicleFile(write("model: [six_dof\n")), InputError);
  EXPECT_THROW(readVehicleFile(write("- just\n- a list\n")), InputError);
  EXPECT_THROW(readVehicleFile(write("")), InputError);
}

}  // namespace
}  // namespace seahold::io
