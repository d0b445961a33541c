// The description of one parameter of a parameter struct (StrutParams, AxleParams,
// LoadCase, TruckParams, ControllerParams): its file key, the member it sets, its unit,
// its bounds, which strut kinds it applies to, when a file must give it, and one line
// of meaning. Each struct has one table of these (parameter_tables.hpp); the file
// loader, the design keys, the MPI codec, the fitted-strut writer, `hydroride params`
// and the validation all iterate it, so a parameter is declared once.
//
// Defaults are the struct's default member initialisers: a table never repeats them
// (`value_text(Param, S{})` shows one). Nothing here allocates except the text helpers;
// nothing throws.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace hydroride {

enum class ParamType {
  real,    // a double member
  count,   // an int member (a number of holes or valves)
  choice,  // an enum member, named by one of `choices` in files
  preset,  // a file key that is no member: it sets other members (gas_constants)
};

// Which strut kinds a parameter applies to, as a bit mask; structs without kinds use
// kAnyKind everywhere.
inline constexpr unsigned kGasStrut = 1u, kLinearStrut = 2u, kAnyKind = kGasStrut | kLinearStrut;

// An interval, either end open or closed, possibly unbounded.
struct ParamBounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  constexpr bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);  // false for NaN
  }
  // The expectation a file error states: "must be > 0", "must be within (0, 2]".
  std::string text() const {
    const auto number = [](double x) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.10g", x);
      return std::string(buffer);
    };
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && !has_hi) return std::string(lo_open ? "must be > " : "must be >= ") + number(lo);
    if (!has_lo && has_hi) return std::string(hi_open ? "must be < " : "must be <= ") + number(hi);
    if (!has_lo && !has_hi) return "must be a finite number";
    return std::string("must be within ") + (lo_open ? "(" : "[") + number(lo) + ", " + number(hi) +
           (hi_open ? ")" : "]");
  }
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();
constexpr ParamBounds positive() { return {0.0, kUnbounded, true, false}; }
constexpr ParamBounds non_negative() { return {0.0, kUnbounded, false, false}; }
constexpr ParamBounds closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr ParamBounds open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr ParamBounds any_number() { return {}; }

template <class S>
struct Param {
  std::string_view key;      // in files, design keys, --set and the fitted-strut writer
  ParamType type = ParamType::real;
  double S::*real = nullptr;                // type real, a direct member
  double& (*nested)(S&) = nullptr;          // type real, a member of a member
  int S::*count = nullptr;                  // type count
  std::span<const std::string_view> choices;  // type choice or preset: the names in files
  int (*get_choice)(const S&) = nullptr;    // type choice: the member's index in `choices`
  void (*set_choice)(S&, int) = nullptr;    // type choice or preset
  std::string_view unit;                    // SI, "-" when dimensionless
  ParamBounds bounds;                       // of the value (reals and counts)
  unsigned kinds = kAnyKind;                // strut kinds it applies to
  unsigned required_for = 0;                // kinds whose files must give it
  std::string_view required_if;             // ...or must, when this count key is > 0
  std::string_view meaning;                 // one line, for `hydroride params`
  std::string_view bound_text;              // the expectation, when bounds.text() says too little
  // The default lies outside the bounds on purpose: a sentinel ("derive it") that a
  // file cannot give but a struct may hold.
  bool sentinel_default = false;

  bool applies_to(unsigned kind) const { return (kinds & kind) != 0; }
  bool designable() const { return type == ParamType::real; }
  double& real_of(S& s) const { return real ? s.*real : nested(s); }
  double real_of(const S& s) const { return real ? s.*real : nested(const_cast<S&>(s)); }
  std::string expectation() const { return bound_text.empty() ? bounds.text() : std::string(bound_text); }
};

// A real parameter of a struct without kinds: required in files, or optional.
template <class S>
constexpr Param<S> real_param(std::string_view key, double S::*member, std::string_view unit, ParamBounds bounds,
                              bool required, std::string_view meaning) {
  Param<S> p;
  p.key = key;
  p.real = member;
  p.unit = unit;
  p.bounds = bounds;
  p.required_for = required ? kAnyKind : 0u;
  p.meaning = meaning;
  return p;
}

// An enum member of S, named in files by `choices`, which list the enum's values in order.
// The member is a template argument so that the accessors stay plain function pointers.
template <class S, auto Member>
constexpr Param<S> choice_param(std::string_view key, std::span<const std::string_view> choices, unsigned kinds,
                                std::string_view meaning) {
  using Enum = std::remove_reference_t<decltype(std::declval<S&>().*Member)>;
  Param<S> p;
  p.key = key;
  p.type = ParamType::choice;
  p.choices = choices;
  p.get_choice = [](const S& s) { return static_cast<int>(s.*Member); };
  p.set_choice = [](S& s, int k) { s.*Member = static_cast<Enum>(k); };
  p.unit = "-";
  p.kinds = kinds;
  p.meaning = meaning;
  return p;
}

// The first parameter of `table` (applying to `kind`) whose value in `s` is out of its
// bounds, or nullptr. A sentinel default passes when it equals the struct's default.
template <class S>
const Param<S>* first_out_of_bounds(std::span<const Param<S>> table, const S& s, unsigned kind) {
  static const S defaults{};
  for (const Param<S>& p : table) {
    if (!p.applies_to(kind)) continue;
    switch (p.type) {
      case ParamType::real: {
        const double v = p.real_of(s);
        if (p.sentinel_default && v == p.real_of(defaults)) break;
        if (!p.bounds.contains(v)) return &p;
        break;
      }
      case ParamType::count:
        if (!p.bounds.contains(s.*p.count)) return &p;
        break;
      case ParamType::choice: {
        const int index = p.get_choice(s);
        if (index < 0 || index >= static_cast<int>(p.choices.size())) return &p;
        break;
      }
      case ParamType::preset:
        break;
    }
  }
  return nullptr;
}

// A parameter's value in `s`: the shortest text that reads back as the same double for
// reals, the name for choices, "" for presets.
template <class S>
std::string value_text(const Param<S>& p, const S& s) {
  char buffer[40];
  switch (p.type) {
    case ParamType::real: {
      const auto end = std::to_chars(buffer, buffer + sizeof buffer, p.real_of(s)).ptr;
      return std::string(buffer, end);
    }
    case ParamType::count:
      return std::to_string(s.*p.count);
    case ParamType::choice:
      return std::string(p.choices[p.get_choice(s)]);
    case ParamType::preset:
      break;
  }
  return "";
}

// The entry named `key`, or nullptr.
template <class S>
const Param<S>* find_param(std::span<const Param<S>> table, std::string_view key) {
  for (const Param<S>& p : table) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

// The number of members of the aggregate S (each member counts once, whatever its type),
// for the static_asserts that hold each table to its struct.
namespace param_detail {
struct AnyMember {
  template <class T>
  constexpr operator T() const;  // never defined: only unevaluated contexts ask
};
}  // namespace param_detail

template <class S, class... Members>
constexpr std::size_t member_count() {
  if constexpr (requires { S{Members{}..., param_detail::AnyMember{}}; })
    return member_count<S, Members..., param_detail::AnyMember>();
  else
    return sizeof...(Members);
}

}  // namespace hydroride
