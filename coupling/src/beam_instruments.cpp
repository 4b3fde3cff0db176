#include "beam_instruments.hpp"

#include <stdexcept>

#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/setting_error.hpp"

namespace mesofrac::coupling {

BeamInstruments beamInstruments(const LoadingSettings& l, const core::MesoStructure& band) {
  BeamInstruments b;
  try {
    b.plate = loadingPlate(band, 0.5 * l.plateWidth);
  } catch (const std::invalid_argument& e) {
    throw SettingError("Loading/Plate Width", settingNumberText(l.plateWidth), e.what());
  }
  try {
    b.cmod = bottomOpeningGauge(band, 0.0, 0.5 * l.cmodGaugeLength);
  } catch (const std::invalid_argument& e) {
    throw SettingError("Loading/CMOD Gauge Length", settingNumberText(l.cmodGaugeLength), e.what());
  }
  if (l.control != RunControl::Gauge) return b;
  for (int g = 0; g < l.gaugeCount; ++g) {
    const double centre = (g - 0.5 * (l.gaugeCount - 1)) * l.gaugeLength;
    try {
      b.gauges.push_back(bottomOpeningGauge(band, centre, 0.5 * l.gaugeLength));
    } catch (const std::invalid_argument& e) {
      throw SettingError("Loading/Gauge Length", settingNumberText(l.gaugeLength), e.what());
    }
  }
  return b;
}

}  // namespace mesofrac::coupling
