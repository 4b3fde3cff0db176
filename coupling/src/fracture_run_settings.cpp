#include "mesofrac/coupling/fracture_run_settings.hpp"

#include "mesofrac/coupling/setting_error.hpp"

namespace mesofrac::coupling {

namespace {

template <class E, std::size_t N>
std::string quoted(const ChoiceTable<E, N>& table, E value) {
  return "'" + choiceName(table, value) + "'";
}

bool isSymmetricOnly(LinearSolverChoice c) {
  return c == LinearSolverChoice::CgMueLu || c == LinearSolverChoice::CgIfpack2 || c == LinearSolverChoice::DirectCholesky ||
         c == LinearSolverChoice::CgCholesky;
}

}  // namespace

ElasticConstants MaterialSettings::elasticConstants() const {
  ElasticConstants c;
  c.matrixModulus = matrixModulus;
  c.aggregateModulus = aggregateToMatrixRatio * matrixModulus;
  c.alpha = alpha;
  return c;
}

core::CslParameters MaterialSettings::cslParameters() const {
  core::CslParameters c;
  c.alpha = alpha;
  c.ft = tensileStrength;
  c.gt = tensileFractureEnergy;
  c.fs = shearStrengthRatio * tensileStrength;
  c.gs = shearEnergyRatio * tensileFractureEnergy;
  c.fc = compressiveStrengthRatio * tensileStrength;
  c.kc = compressiveHardeningRatio * matrixModulus;
  return c;
}

void FractureRunSettings::validate() const {
  if (specimen.kind != core::Specimen::Kind::ThreePointBendBeam)
    throw SettingError("Specimen/Type", "'Prism'", "a run breaks a beam: set Type: Three-Point Bend Beam");
  try {
    core::validateSpecimen(specimen);
  } catch (const std::invalid_argument& e) {
    throw SettingError("Specimen", "these sizes", e.what());
  }
  if (!(mesoStructure.dMin < mesoStructure.dMax))
    throw SettingError("Meso-Structure/Minimum Grain Diameter", settingNumberText(mesoStructure.dMin),
                       "must be smaller than Maximum Grain Diameter = " + settingNumberText(mesoStructure.dMax));
  try {
    core::validatePlacement(specimen, mesoStructure);
  } catch (const std::invalid_argument& e) {
    throw SettingError("Meso-Structure", "these grains", e.what());
  }

  const FiniteElementSettings& fe = finiteElements;
  if (fe.interfaceRotations == InterfaceRotations::Free && mesoStructure.interfaceSubdivision > 1)
    throw SettingError("Finite Elements/Interface Rotations", "'Free'",
                       "free rotations need Meso-Structure/Interface Subdivision: 1 (the particles between FE "
                       "nodes have no translations of their own), not " +
                           std::to_string(mesoStructure.interfaceSubdivision));
  if (fe.gradingRatio > 1 && fe.maximumElementSize < fe.elementSize)
    throw SettingError("Finite Elements/Maximum Element Size", settingNumberText(fe.maximumElementSize),
                       "a graded mesh's largest element must be at least Finite Elements/Element Size (" +
                           settingNumberText(fe.elementSize) + ")");

  const LoadingSettings& l = loading;
  const double band = specimen.bandWidth;
  if (l.control == RunControl::Cmod && !specimen.hasNotch())
    throw SettingError("Loading/Control", "'CMOD'", "CMOD control needs a notch (Specimen/Notch Depth > 0); use 'Displacement' or 'Load'");
  if (l.control == RunControl::Gauge && l.gaugeCount * l.gaugeLength > band)
    throw SettingError("Loading/Gauge Count", std::to_string(l.gaugeCount),
                       "the gauges (Gauge Count x Gauge Length = " + settingNumberText(l.gaugeCount * l.gaugeLength) +
                           " m) must lie on the discrete band of width " + settingNumberText(band) + " m");
  if (l.minimumIncrement > l.initialIncrement)
    throw SettingError("Loading/Minimum Increment", settingNumberText(l.minimumIncrement),
                       "must not exceed Initial Increment = " + settingNumberText(l.initialIncrement));
  if (l.initialIncrement > l.maximumIncrement)
    throw SettingError("Loading/Initial Increment", settingNumberText(l.initialIncrement),
                       "must not exceed Maximum Increment = " + settingNumberText(l.maximumIncrement));
  if (l.plateWidth >= band)
    throw SettingError("Loading/Plate Width", settingNumberText(l.plateWidth),
                       "the plate must lie on the discrete band: less than Specimen/Band Width = " + settingNumberText(band));
  if (l.cmodGaugeLength >= band)
    throw SettingError("Loading/CMOD Gauge Length", settingNumberText(l.cmodGaugeLength),
                       "the gauge must lie on the discrete band: less than Specimen/Band Width = " + settingNumberText(band));

  const SolverSettings& s = solver;
  if (s.linear.choice == LinearSolverChoice::DirectKlu2)
    throw SettingError("Solver/Linear Solver", "'KLU2'",
                       "not for runs: Amesos2 KLU2 (Trilinos 13.2) returned wrong solutions for the coupled beam; "
                       "use 'Cholesky', 'CG+MueLu' or 'GMRES+MueLu'");
  if (s.path.stiffness == StiffnessKind::Tangent && isSymmetricOnly(s.linear.choice))
    throw SettingError("Solver/Stiffness", "'Tangent'",
                       "the consistent tangent is not symmetric: set Solver/Linear Solver to 'GMRES+Cholesky' or 'GMRES+MueLu' (got " +
                           quoted(kLinearSolverNames, s.linear.choice) + ")");
  if (l.dissipationControl == DissipationControl::AfterPeak && s.path.stiffness != StiffnessKind::Tangent)
    throw SettingError("Loading/Dissipation Control", "'After Peak'",
                       "energy release control needs Solver/Stiffness: Tangent (with the secant its iteration does not "
                       "converge) and a GMRES solver such as 'GMRES+Cholesky'");
  if (s.linear.tolerance > s.path.tolerance)
    throw SettingError("Solver/Linear Tolerance", settingNumberText(s.linear.tolerance),
                       "must not exceed Solver/Tolerance = " + settingNumberText(s.path.tolerance) +
                           " (the out-of-balance force cannot fall below the linear solver's error)");
}

}  // namespace mesofrac::coupling
