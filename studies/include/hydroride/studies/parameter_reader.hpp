// Reads the parameters of one parameter table (hydroride/parameter_tables.hpp) from a
// file's table: each key that applies to the strut kind, checked against the table's
// bounds as it enters. A bad value throws the TableReader's one-line InputError naming
// the file, the key, the value and the expectation; a required key that is missing
// throws "missing". Keys left out keep the struct's value (its default). The reader marks
// every key it reads, so the caller's finish() rejects the rest.
#pragma once

#include <span>
#include <string>

#include "hydroride/parameter_table.hpp"
#include "hydroride/studies/table_reader.hpp"

namespace hydroride::studies {

// True when a file of strut kind `kind` must give `p`: always for its kinds, or when the
// count it depends on (read before it: tables list counts first) is > 0.
template <class S>
bool parameter_required(std::span<const Param<S>> table, const Param<S>& p, const S& s, unsigned kind) {
  if (p.required_for & kind) return true;
  if (p.required_if.empty()) return false;
  const Param<S>* count = find_param(table, p.required_if);
  return count && count->type == ParamType::count && s.*(count->count) > 0;
}

template <class S>
void read_parameter(TableReader& in, std::span<const Param<S>> table, const Param<S>& p, S& s, unsigned kind) {
  const bool required = parameter_required(table, p, s, kind);
  switch (p.type) {
    case ParamType::real: {
      double& value = p.real_of(s);
      if (!in.has(p.key) && !required) {
        in.skip(p.key);
        return;
      }
      const double read = in.number(p.key);  // "missing (a number is required)" when absent
      if (!p.bounds.contains(read)) in.fail(p.key, p.expectation());
      value = read;
      return;
    }
    case ParamType::count: {
      if (required && !in.has(p.key)) in.fail(p.key, "missing (an integer count is required)");
      s.*p.count = static_cast<int>(in.integer_or(p.key, s.*p.count, static_cast<std::int64_t>(p.bounds.lo),
                                                  static_cast<std::int64_t>(p.bounds.hi)));
      return;
    }
    case ParamType::choice:
    case ParamType::preset: {
      in.skip(p.key);
      if (!in.has(p.key)) return;  // no choice is required: the struct's default stands
      const std::string name = in.string(p.key);
      std::string allowed;
      for (std::size_t k = 0; k < p.choices.size(); ++k) {
        if (name == p.choices[k]) {
          p.set_choice(s, static_cast<int>(k));
          return;
        }
        allowed += (allowed.empty() ? "" : ", ") + std::string(p.choices[k]);
      }
      in.fail(p.key, "expected one of: " + allowed);
    }
  }
}

// Every parameter of `table` that applies to `kind`, in the table's order.
template <class S>
void read_parameters(TableReader& in, std::span<const Param<S>> table, S& s, unsigned kind = kAnyKind) {
  for (const Param<S>& p : table) {
    if (p.applies_to(kind)) read_parameter(in, table, p, s, kind);
  }
}

}  // namespace hydroride::studies
