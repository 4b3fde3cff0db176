#pragma once
// The names of the enumerated settings of a fracture run, one table per enumeration: the input
// schema's validators list them and the translation of an input file looks values up in them, so
// a choice is spelled in one place.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mesofrac/core/specimen.hpp"
#include "mesofrac/coupling/coupled_beam_model.hpp"
#include "mesofrac/coupling/fracture_model.hpp"
#include "mesofrac/coupling/linear_system.hpp"
#include "mesofrac/coupling/path_following.hpp"

namespace mesofrac::coupling {

template <class E>
struct NamedChoice {
  std::string_view name;
  E value;
};

template <class E, std::size_t N>
using ChoiceTable = std::array<NamedChoice<E>, N>;

/// Every name of a table, in its order (for validators and help texts).
template <class E, std::size_t N>
std::vector<std::string> choiceNames(const ChoiceTable<E, N>& table) {
  std::vector<std::string> names;
  for (const auto& c : table) names.emplace_back(c.name);
  return names;
}

/// The value named `name`; std::invalid_argument for a name not in the table.
template <class E, std::size_t N>
E choiceValue(const ChoiceTable<E, N>& table, std::string_view name) {
  for (const auto& c : table)
    if (c.name == name) return c.value;
  throw std::invalid_argument("unknown choice '" + std::string(name) + "'");
}

/// The name of `value`.
template <class E, std::size_t N>
std::string choiceName(const ChoiceTable<E, N>& table, E value) {
  for (const auto& c : table)
    if (c.value == value) return std::string(c.name);
  throw std::invalid_argument("a value without a name");
}

/// What the run controls (Loading/Control).
enum class RunControl { Cmod, Gauge, Displacement, Load };
/// What Solver/Tolerance is relative to (Solver/Out-of-Balance Reference).
enum class BalanceReference { CurrentLoad, LargestLoad };
/// Whether steps prescribe their dissipated energy after the peak (Loading/Dissipation Control).
enum class DissipationControl { Off, AfterPeak };

inline constexpr ChoiceTable<core::Specimen::Kind, 2> kSpecimenTypeNames{
    {{"Three-Point Bend Beam", core::Specimen::Kind::ThreePointBendBeam}, {"Prism", core::Specimen::Kind::Prism}}};
inline constexpr ChoiceTable<RunControl, 4> kRunControlNames{{{"CMOD", RunControl::Cmod},
                                                              {"Gauge", RunControl::Gauge},
                                                              {"Displacement", RunControl::Displacement},
                                                              {"Load", RunControl::Load}}};
inline constexpr ChoiceTable<BalanceReference, 2> kBalanceReferenceNames{
    {{"Current Load", BalanceReference::CurrentLoad}, {"Largest Load", BalanceReference::LargestLoad}}};
inline constexpr ChoiceTable<DissipationControl, 2> kDissipationControlNames{
    {{"Off", DissipationControl::Off}, {"After Peak", DissipationControl::AfterPeak}}};
inline constexpr ChoiceTable<StiffnessKind, 2> kStiffnessNames{{{"Secant", StiffnessKind::Secant}, {"Tangent", StiffnessKind::Tangent}}};
inline constexpr ChoiceTable<LineSearchKind, 2> kLineSearchNames{
    {{"None", LineSearchKind::None}, {"Backtrack", LineSearchKind::Backtrack}}};
inline constexpr ChoiceTable<InterfaceRotations, 2> kInterfaceRotationNames{
    {{"Slaved", InterfaceRotations::Slaved}, {"Free", InterfaceRotations::Free}}};
inline constexpr ChoiceTable<InterfaceContacts, 2> kInterfaceContactNames{
    {{"Damaging", InterfaceContacts::Damaging}, {"Elastic", InterfaceContacts::Elastic}}};
inline constexpr ChoiceTable<LinearSolverChoice, 7> kLinearSolverNames{{{"CG+MueLu", LinearSolverChoice::CgMueLu},
                                                                        {"GMRES+MueLu", LinearSolverChoice::GmresMueLu},
                                                                        {"CG+Ifpack2", LinearSolverChoice::CgIfpack2},
                                                                        {"Cholesky", LinearSolverChoice::DirectCholesky},
                                                                        {"CG+Cholesky", LinearSolverChoice::CgCholesky},
                                                                        {"GMRES+Cholesky", LinearSolverChoice::GmresCholesky},
                                                                        {"KLU2", LinearSolverChoice::DirectKlu2}}};
inline constexpr ChoiceTable<LinearSolverSettings::FactorReuse, 2> kFactorReuseNames{
    {{"Iteration Limit", LinearSolverSettings::FactorReuse::IterationLimit}, {"Cost", LinearSolverSettings::FactorReuse::Cost}}};
inline constexpr ChoiceTable<LinearSolverSettings::FactorPrecision, 2> kFactorPrecisionNames{
    {{"Double", LinearSolverSettings::FactorPrecision::Double}, {"Single", LinearSolverSettings::FactorPrecision::Single}}};
inline constexpr ChoiceTable<LinearSolverSettings::BorderedSolve, 2> kBorderedSolveNames{
    {{"Augmented", LinearSolverSettings::BorderedSolve::Augmented}, {"Two Solves", LinearSolverSettings::BorderedSolve::TwoSolves}}};

}  // namespace mesofrac::coupling
