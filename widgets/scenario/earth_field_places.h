// The Truth panel's place list (docs/earth-field.md, "Places"): ports and airfields an engineer
// picks for a trial, with their coordinates, for truth.earth_field.
#pragma once

#include <vector>

namespace compensim::widgets {

struct NamedPlace {
  const char* name;  ///< English; translated in the context "compensim::Places"
  double lat_deg;    ///< geodetic latitude, degrees north
  double lon_deg;    ///< longitude, degrees east
  double height_m;   ///< the ground's elevation above sea level, taken as the height above WGS84
};

/// Ports to 0.01° (about 1 km: a few nT of field), airfields at their aerodrome reference
/// points to 0.001°. A height above sea level stands for the height above the ellipsoid: the
/// geoid lies 25–30 m above WGS84 there, which changes H and Z by less than 1 nT (the field
/// falls off as r⁻³: 3 · 50 µT / 6371 km ≈ 0.024 nT per metre).
const std::vector<NamedPlace>& earth_field_places();

}  // namespace compensim::widgets
