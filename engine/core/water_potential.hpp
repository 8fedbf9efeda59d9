#pragma once
// Air relative humidity <-> water potential, the Kelvin relation Psi = (R T / Vw) ln RH
// (Nobel, Physicochemical and Environmental Plant Physiology, 4th ed., eq. 2.22). At 25 °C, RT/Vw = 137.7 MPa:
// air at 99.78 % RH pulls water like Psi_e = -0.3 MPa, at 99.46 % like -0.75 MPa.
namespace cellsim {

constexpr double kGasConstant_J_mol_K = 8.314;
constexpr double kWaterMolarVolume_m3_mol = 1.8e-5;   // partial molar volume of liquid water Vw
constexpr double kRoomTemperature_K = 298.15;

double waterPotentialFromHumidity_Pa(double relative_humidity, double temperature_K);  // RH as 0..1
double humidityFromWaterPotential(double potential_Pa, double temperature_K);          // RH as 0..1

}  // namespace cellsim
