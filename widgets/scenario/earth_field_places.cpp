#include "scenario/earth_field_places.h"

#include <QtGlobal>

namespace compensim::widgets {

const std::vector<NamedPlace>& earth_field_places() {
  static const std::vector<NamedPlace> places = {
      {QT_TRANSLATE_NOOP("compensim::Places", "Odesa, port"), 46.49, 30.74, 0},
      {QT_TRANSLATE_NOOP("compensim::Places", "Chornomorsk, port"), 46.30, 30.66, 0},
      {QT_TRANSLATE_NOOP("compensim::Places", "Mykolaiv, port"), 46.95, 31.97, 0},
      // Aerodrome reference points and elevations: KBP 427 ft, IEV 587 ft, LWO 1071 ft.
      {QT_TRANSLATE_NOOP("compensim::Places", "Kyiv-Boryspil airport (KBP)"), 50.345, 30.895, 130},
      {QT_TRANSLATE_NOOP("compensim::Places", "Kyiv-Zhuliany airport (IEV)"), 50.402, 30.450, 179},
      {QT_TRANSLATE_NOOP("compensim::Places", "Lviv airport (LWO)"), 49.813, 23.956, 326},
  };
  return places;
}

}  // namespace compensim::widgets
