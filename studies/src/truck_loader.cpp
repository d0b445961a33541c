// Reads a truck file: the parameters of [truck], its axles and load cases through their
// parameter tables (hydroride/parameter_tables.hpp), its body points and fatigue settings
// here, and both struts (strut_loader.cpp).
#include "hydroride/studies/truck_loader.hpp"

#include "hydroride/parameter_tables.hpp"
#include "hydroride/studies/parameter_reader.hpp"

namespace hydroride::studies {

namespace {

// A table read whole through its parameter table into `value`: finish() rejects any key
// no parameter reads.
template <class S>
S read_whole_table(TableReader table, std::span<const Param<S>> parameters, S value = {}) {
  read_parameters(table, parameters, value);
  table.finish();
  return value;
}

LoadCase read_load_case(TableReader table, const std::string& name) {
  LoadCase load;
  load.name = name;
  return read_whole_table(std::move(table), load_case_parameters(), std::move(load));
}

BodyPoint read_point(TableReader table, const std::string& name) {
  BodyPoint point;
  point.name = name;
  // A point of the body: within 50 m of the front axle along and 20 m across and up (a
  // haul truck is some 15 m long and 10 m wide); beyond, no truck has it.
  point.x_behind_front_axle_m = table.in_range("x_behind_front_axle_m", -50.0, 50.0);
  point.y_left_m = table.in_range_or("y_left_m", -20.0, 20.0, 0.0);
  point.height_m = table.in_range_or("height_m", 0.0, 20.0, 0.0);
  table.finish();
  return point;
}

// The Wöhler exponent, reference range and count of an S-N curve, each over `fallback`.
SnCurve read_sn_curve(TableReader& table, const SnCurve& fallback) {
  SnCurve curve = fallback;
  if (table.has("wohler_exponent")) {
    curve.wohler_exponent = table.positive("wohler_exponent");
    // Past 20, S^m of a force range in newtons overflows a double.
    if (curve.wohler_exponent > 20.0) table.fail("wohler_exponent", "must be within (0, 20]");
  }
  curve.reference_range_N = table.positive_or("reference_range_N", fallback.reference_range_N);
  curve.reference_cycles = table.positive_or("reference_cycles", fallback.reference_cycles);
  return curve;
}

// [truck.fatigue]: defaults for every channel, then [truck.fatigue.<channel>] overrides.
FatigueParams read_fatigue(TableReader table) {
  FatigueParams fatigue;
  fatigue.enabled = table.boolean_or("enabled", true);
  fatigue.del_reference_cycles_per_hour =
      table.positive_or("del_reference_cycles_per_hour", fatigue.del_reference_cycles_per_hour);
  const SnCurve all = read_sn_curve(table, SnCurve{});
  fatigue.channels.fill(all);
  fatigue.body_point_wohler_exponent = all.wohler_exponent;
  for (const std::string& key : table.keys()) {
    if (key == "enabled" || key == "del_reference_cycles_per_hour" || key == "wohler_exponent" ||
        key == "reference_range_N" || key == "reference_cycles")
      continue;
    if (key == kBodyPointFatigueTable) {  // the points' DEL has an exponent and nothing else
      TableReader sub = table.table(key);
      fatigue.body_point_wohler_exponent = read_sn_curve(sub, all).wohler_exponent;
      if (sub.has("reference_range_N") || sub.has("reference_cycles"))
        sub.fail(sub.has("reference_range_N") ? "reference_range_N" : "reference_cycles",
                 "the body points have a DEL only (no S-N curve): set wohler_exponent alone");
      sub.finish();
      continue;
    }
    int channel = -1;
    for (int k = 0; k < kFatigueChannels; ++k) {
      if (key == kFatigueChannelNames[k]) channel = k;
    }
    if (channel < 0) {
      std::string known;
      for (const char* name : kFatigueChannelNames) known += std::string(known.empty() ? "" : ", ") + name;
      table.fail(key, "unknown force channel (known: " + known + "; or " + kBodyPointFatigueTable + ")");
    }
    TableReader sub = table.table(key);
    fatigue.channels[channel] = read_sn_curve(sub, all);
    sub.finish();
  }
  table.finish();
  return fatigue;
}

}  // namespace

TruckParams read_truck(const StudyDocument& document) {
  TableReader root = TableReader::root(document);
  TableReader truck_table = root.table("truck");
  TruckParams truck;
  read_parameters(truck_table, truck_parameters(), truck);
  truck.front = read_whole_table(truck_table.table("front"), axle_parameters());
  truck.rear = read_whole_table(truck_table.table("rear"), axle_parameters());

  TableReader loads = truck_table.table("load_case");
  for (const auto& name : loads.keys()) truck.load_cases.push_back(read_load_case(loads.table(name), name));
  if (truck.load_cases.empty()) loads.fail_table("defines no load case");
  loads.finish();

  if (auto points = truck_table.optional_table("point")) {
    for (const auto& name : points->keys()) truck.points.push_back(read_point(points->table(name), name));
    points->finish();
  }
  if (auto fatigue = truck_table.optional_table("fatigue")) truck.fatigue = read_fatigue(*fatigue);
  truck_table.finish();

  TableReader struts = root.table("strut");
  TableReader front = struts.table("front");
  truck.strut_front = read_strut_params(front);
  front.finish();
  TableReader rear = struts.table("rear");
  truck.strut_rear = read_strut_params(rear);
  rear.finish();
  struts.finish();
  return truck;
}

}  // namespace hydroride::studies
