#include "engine/core/param.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cellsim {

ParamSpec realParam(std::string key, std::string unit, double def, double min, double max, std::string help,
                    bool live) {
    ParamSpec s;
    s.key = std::move(key);
    s.type = ParamType::Real;
    s.unit = std::move(unit);
    s.default_value = def;
    s.min = min;
    s.max = max;
    s.help = std::move(help);
    s.live = live;
    return s;
}

ParamSpec intParam(std::string key, double def, double min, double max, std::string help) {
    ParamSpec s = realParam(std::move(key), "1", def, min, max, std::move(help));
    s.type = ParamType::Integer;
    return s;
}

ParamSpec boolParam(std::string key, bool def, std::string help) {
    ParamSpec s = realParam(std::move(key), "1", def ? 1 : 0, 0, 1, std::move(help));
    s.type = ParamType::Boolean;
    return s;
}

ParamSpec choiceParam(std::string key, std::vector<std::string> choices, int def_index, std::string help) {
    ParamSpec s = realParam(std::move(key), "", def_index, 0, static_cast<double>(choices.size()) - 1,
                            std::move(help));
    s.type = ParamType::Choice;
    s.choices = std::move(choices);
    return s;
}

ParamSet::ParamSet(std::string table, const std::vector<ParamSpec>* specs) : table_(std::move(table)), specs_(specs) {
    values_.reserve(specs->size());
    for (const auto& s : *specs) values_.push_back(s.default_value);
}

int ParamSet::indexOf(std::string_view key) const {
    if (!specs_) return -1;
    for (std::size_t i = 0; i < specs_->size(); ++i)
        if ((*specs_)[i].key == key) return static_cast<int>(i);
    return -1;
}

double ParamSet::real(std::string_view key) const {
    const int i = indexOf(key);
    if (i < 0) throw std::logic_error("no parameter '" + std::string(key) + "' in [" + table_ + "]");
    return values_[i];
}

const std::string& ParamSet::choice(std::string_view key) const {
    const int i = indexOf(key);
    if (i < 0) throw std::logic_error("no parameter '" + std::string(key) + "' in [" + table_ + "]");
    return (*specs_)[i].choices.at(static_cast<std::size_t>(values_[i]));
}

std::string ParamSet::describeExpected(const ParamSpec& s) {
    std::ostringstream o;
    switch (s.type) {
    case ParamType::Real:
        o << "a number in " << s.unit << ", range [" << s.min << ", " << s.max << "]";
        break;
    case ParamType::Integer:
        o << "an integer, range [" << s.min << ", " << s.max << "]";
        break;
    case ParamType::Boolean:
        o << "true or false";
        break;
    case ParamType::Choice: {
        o << "one of";
        for (const auto& c : s.choices) o << " \"" << c << "\"";
        break;
    }
    }
    return o.str();
}

std::string ParamSet::validateNumber(const ParamSpec& s, double v) {
    if (!std::isfinite(v) || v < s.min || v > s.max) return "expected " + describeExpected(s);
    if (s.type == ParamType::Integer && v != std::floor(v)) return "expected " + describeExpected(s);
    return {};
}

}  // namespace cellsim
