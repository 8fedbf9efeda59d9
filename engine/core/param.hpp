#pragma once
// One description per parameter (name, unit, default, range, help) drives the scene loader, the
// `cellsim effects` listing, the --param flag, live changes from the app and saved state (DESIGN lesson 4).
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace cellsim {

enum class ParamType { Real, Integer, Boolean, Choice };

struct ParamSpec {
    std::string key;          // e.g. "shear_modulus_Pa": the unit is part of the name
    ParamType type = ParamType::Real;
    std::string unit;         // SI unit as text, "1" for dimensionless
    double default_value = 0; // Real / Integer / Boolean (0/1)
    double min = 0, max = 0;  // inclusive valid range (Real / Integer)
    std::vector<std::string> choices;  // valid words (Choice); default is choices[default_value]
    std::string help;         // one line: what it is, with its source (MODEL §, paper, measurement)
    bool live = false;        // may change while running (app sliders, protocol stages)
};

// Helpers to write spec tables legibly.
ParamSpec realParam(std::string key, std::string unit, double def, double min, double max, std::string help,
                    bool live = false);
ParamSpec intParam(std::string key, double def, double min, double max, std::string help);
ParamSpec boolParam(std::string key, bool def, std::string help);
ParamSpec choiceParam(std::string key, std::vector<std::string> choices, int def_index, std::string help);

// The values of one group of parameters (an effect's table or a core table), indexed like its specs.
class ParamSet {
public:
    ParamSet() = default;
    ParamSet(std::string table, const std::vector<ParamSpec>* specs);

    const std::string& table() const { return table_; }
    const std::vector<ParamSpec>& specs() const { return *specs_; }
    int indexOf(std::string_view key) const;  // -1 when unknown

    double real(std::string_view key) const;
    int integer(std::string_view key) const { return static_cast<int>(real(key)); }
    bool boolean(std::string_view key) const { return real(key) != 0.0; }
    const std::string& choice(std::string_view key) const;

    // Set by index; the caller has validated type and range (see validate()).
    void setNumber(int index, double v) { values_[index] = v; }
    double number(int index) const { return values_[index]; }
    std::vector<double>& values() { return values_; }

    // Checks v against spec i; returns an empty string when valid, else "expected ... " text.
    static std::string validateNumber(const ParamSpec& s, double v);
    static std::string describeExpected(const ParamSpec& s);

private:
    std::string table_;
    const std::vector<ParamSpec>* specs_ = nullptr;
    std::vector<double> values_;  // Choice stored as index
};

}  // namespace cellsim
