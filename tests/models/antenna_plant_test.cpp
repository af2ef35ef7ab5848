// The assembled antenna plant against the seed's model, computed independently
// (tests/data/seed-references.json: scipy/Octave from the seed's equations).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cosim/models/antenna_plant.hpp"
#include "tests/seed_references.hpp"

using namespace cosim;

namespace {

const nlohmann::json& antenna_reference() {
  return test::seed_references().at("antenna").at("plant");
}

}  // namespace

TEST_CASE("the antenna plant reproduces the seed's A, B, C", "[models][antenna]") {
  Plant plant;
  assemble_antenna_plant(plant);
  const LinearBlock lin = plant.linear_model();
  const auto ref = antenna_reference();

  // The seed orders the states [theta, w, u]; the plant orders them by component.
  const std::vector<std::string> seed_order{"rotor.theta", "rotor.w", "converter.u"};
  const auto theta = *plant.find_output("rotor.theta");
  const auto v = *plant.find_input("v");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto row = static_cast<Eigen::Index>(*plant.find_state(seed_order[i]));
    for (std::size_t j = 0; j < 3; ++j) {
      const auto col = static_cast<Eigen::Index>(*plant.find_state(seed_order[j]));
      // 1e-12: the entries are sums of a few products of the parameters.
      CHECK(lin.A(row, col) == Approx(ref["A"][i][j].get<double>()).margin(1e-12));
    }
    CHECK(lin.B(row, static_cast<Eigen::Index>(v)) ==
          Approx(ref["B"][i].get<double>()).margin(1e-12));
    CHECK(lin.C(static_cast<Eigen::Index>(theta), row) ==
          Approx(ref["C"][i].get<double>()).margin(1e-12));
  }
  CHECK(lin.D(static_cast<Eigen::Index>(theta), static_cast<Eigen::Index>(v)) == 0.0);
  CHECK(plant.linearization_notes().empty());
}

TEST_CASE("a DC motor with inductance adds the current state (seed case 3 model)",
          "[models][dc_motor]") {
  Plant plant;
  plant.add(std::make_unique<DcMotor>("motor", DcMotorParameters{10.0, 8e-3, 0.05}));
  plant.add(std::make_unique<Rotor>("rotor", RotorParameters{3.5e-7, 1e-4, 0.0, 0.0}));
  plant.connect("motor.torque", "rotor.torque");
  plant.connect("rotor.w", "motor.w");
  plant.connect_input("v", "motor.v");
  plant.connect_input("tau_load", "rotor.tau_load");
  plant.finalize();
  const LinearBlock lin = plant.linear_model();
  const nlohmann::json& ref = test::seed_references().at("dc_motor").at("plant");
  const auto c = static_cast<Eigen::Index>(*plant.find_state("motor.i"));
  const auto w = static_cast<Eigen::Index>(*plant.find_state("rotor.w"));
  const Eigen::Index idx[2] = {c, w};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      CHECK(lin.A(idx[i], idx[j]) == Approx(ref["A"][i][j].get<double>()).epsilon(1e-12));
    }
    CHECK(lin.B(idx[i], 0) == Approx(ref["B"][i].get<double>()).margin(1e-9));
    CHECK(lin.B(idx[i], 1) == Approx(ref["E_load"][i].get<double>()).margin(1e-6));
  }
}

TEST_CASE("converter voltage limits clamp the command and are named in the linear model",
          "[models][converter]") {
  const Converter conv("converter", ConverterParameters{0.5, -2.0, 3.0});
  double dxdt = 0.0;
  const double x = 1.0;
  const double v_high = 10.0;
  conv.derivatives(0.0, {&x, 1}, {&v_high, 1}, {&dxdt, 1});
  CHECK(dxdt == Approx((3.0 - 1.0) / 0.5));
  const double v_low = -10.0;
  conv.derivatives(0.0, {&x, 1}, {&v_low, 1}, {&dxdt, 1});
  CHECK(dxdt == Approx((-2.0 - 1.0) / 0.5));
  CHECK_THAT(conv.linearization_note(), Catch::Contains("voltage limits ignored"));
  CHECK_THROWS_WITH(Converter("c", ConverterParameters{0.0, {}, {}}),
                    Catch::Contains("tau must be > 0"));
  CHECK_THROWS_WITH(Converter("c", ConverterParameters{1.0, 2.0, 1.0}),
                    Catch::Contains("v_min must be below v_max"));
}

TEST_CASE("plant wiring errors name what is wrong", "[models][plant]") {
  SECTION("unknown input") {
    Plant plant;
    plant.add(std::make_unique<Rotor>("rotor", RotorParameters{1.0, 0.0, 0.0, 0.0}));
    plant.connect("rotor.w", "rotor.speed");
    CHECK_THROWS_WITH(plant.finalize(), Catch::Contains("no component input 'rotor.speed'"));
  }
  SECTION("duplicate names") {
    Plant plant;
    plant.add(std::make_unique<Rotor>("rotor", RotorParameters{1.0, 0.0, 0.0, 0.0}));
    CHECK_THROWS_WITH(
        plant.add(std::make_unique<Rotor>("rotor", RotorParameters{1.0, 0.0, 0.0, 0.0})),
        Catch::Contains("two components are named 'rotor'"));
  }
  SECTION("algebraic loop") {
    Plant plant;
    plant.add(std::make_unique<DcMotor>("m1", DcMotorParameters{1.0, 0.0, 1.0}));
    plant.add(std::make_unique<DcMotor>("m2", DcMotorParameters{1.0, 0.0, 1.0}));
    plant.connect("m1.torque", "m2.v");
    plant.connect("m2.torque", "m1.v");
    CHECK_THROWS_WITH(plant.finalize(), Catch::Contains("algebraic loop") && Catch::Contains("m1"));
  }
}
