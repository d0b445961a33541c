#include "hydroride/studies/truck_loader.hpp"

namespace hydroride::studies {

namespace {

AxleParams read_axle(TableReader table) {
  AxleParams axle;
  axle.unsprung_mass_kg = table.positive("unsprung_mass_kg");
  axle.tyre_stiffness_Npm = table.positive("tyre_stiffness_Npm");
  axle.tyre_damping_Nspm = table.non_negative_or("tyre_damping_Nspm", 0.0);
  axle.strut_spacing_m = table.positive("strut_spacing_m");
  table.finish();
  return axle;
}

LoadCase read_load_case(TableReader table, const std::string& name) {
  LoadCase load;
  load.name = name;
  load.sprung_mass_kg = table.positive("sprung_mass_kg");
  const double share = table.number("front_axle_share");
  if (!(share > 0.0 && share < 1.0)) table.fail("front_axle_share", "must be within (0, 1)");
  load.front_axle_share = share;
  load.pitch_inertia_kgm2 = table.positive("pitch_inertia_kgm2");
  load.roll_inertia_kgm2 = table.positive("roll_inertia_kgm2");
  load.cg_height_m = table.positive("cg_height_m");
  table.finish();
  return load;
}

BodyPoint read_point(TableReader table, const std::string& name) {
  BodyPoint point;
  point.name = name;
  point.x_behind_front_axle_m = table.number("x_behind_front_axle_m");
  point.y_left_m = table.number_or("y_left_m", 0.0);
  point.height_m = table.non_negative_or("height_m", 0.0);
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
  for (const std::string& key : table.keys()) {
    if (key == "enabled" || key == "del_reference_cycles_per_hour" || key == "wohler_exponent" ||
        key == "reference_range_N" || key == "reference_cycles")
      continue;
    int channel = -1;
    for (int k = 0; k < kFatigueChannels; ++k) {
      if (key == kFatigueChannelNames[k]) channel = k;
    }
    if (channel < 0) {
      std::string known;
      for (const char* name : kFatigueChannelNames) known += std::string(known.empty() ? "" : ", ") + name;
      table.fail(key, "unknown force channel (known: " + known + ")");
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
  truck.wheelbase_m = truck_table.positive("wheelbase_m");
  truck.pitch_centre_height_m = truck_table.non_negative_or("pitch_centre_height_m", 0.0);
  truck.roll_centre_height_m = truck_table.non_negative_or("roll_centre_height_m", 0.0);
  truck.road_track_m = truck_table.positive("road_track_m");
  truck.front = read_axle(truck_table.table("front"));
  truck.rear = read_axle(truck_table.table("rear"));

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
