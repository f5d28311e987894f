#include "engine/export/maya_time_unit.h"

#include <cmath>

namespace engine {

bool mayaTimeUnit(double rate, std::string& unit) {
  struct Unit {
    double rate;
    const char* name;
  };
  // The classic names first: Maya writes them (not "24fps") for these rates.
  static const Unit kUnits[] = {
      {15, "game"},
      {24, "film"},
      {25, "pal"},
      {30, "ntsc"},
      {48, "show"},
      {50, "palf"},
      {60, "ntscf"},
      {2, "2fps"},
      {3, "3fps"},
      {4, "4fps"},
      {5, "5fps"},
      {6, "6fps"},
      {8, "8fps"},
      {10, "10fps"},
      {12, "12fps"},
      {16, "16fps"},
      {20, "20fps"},
      {40, "40fps"},
      {75, "75fps"},
      {80, "80fps"},
      {100, "100fps"},
      {120, "120fps"},
      {125, "125fps"},
      {150, "150fps"},
      {200, "200fps"},
      {240, "240fps"},
      {250, "250fps"},
      {300, "300fps"},
      {375, "375fps"},
      {400, "400fps"},
      {500, "500fps"},
      {600, "600fps"},
      {750, "750fps"},
      {1200, "1200fps"},
      {1500, "1500fps"},
      {2000, "2000fps"},
      {3000, "3000fps"},
      {6000, "6000fps"},
      {24000.0 / 1001, "23.976fps"},
      {30000.0 / 1001, "29.97fps"},
      {48000.0 / 1001, "47.952fps"},
      {60000.0 / 1001, "59.94fps"},
  };
  for (const auto& u : kUnits)
    if (std::abs(rate - u.rate) <= 1e-4 * u.rate) {
      unit = u.name;
      return true;
    }
  return false;
}

} // namespace engine
