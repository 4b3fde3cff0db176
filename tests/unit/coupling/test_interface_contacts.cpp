// The contacts between grains and the band's interface particles: under InterfaceContacts::Elastic
// they never damage, whatever their strain, and give the elastic stiffness and forces; under
// Damaging they follow the CSL law like every other contact. A uniform stretch along the span far
// past the tensile strength must damage the band's contacts, and must leave exactly the interface
// contacts undamaged under Elastic.
#include <gtest/gtest.h>

#include <memory>

#include "mesofrac/core/beam_hex_mesh.hpp"
#include "mesofrac/coupling/fracture_model.hpp"
#include "tiny_beam.hpp"

using namespace mesofrac;
using namespace mesofrac::coupling;

namespace {

struct Beam {
  core::Specimen specimen;
  core::MesoStructure band;
  core::BeamHexMesh mesh;
  std::unique_ptr<CoupledBeamModel> elastic;
  Beam() {
    specimen = test::tinyBeam(0.03);
    band = core::buildMesoStructure(specimen, test::coarseGrains());
    mesh = core::buildBeamHexMesh(specimen, band.placement, test::kCoarseElementSize);
    elastic = std::make_unique<CoupledBeamModel>(band, mesh, test::calibratedConstants(), test::kFeModulus, test::kFePoissonRatio);
  }
  // u_x = strain * x on every node (the slaved interface rotations follow: 1/2 curl of it is 0).
  Eigen::VectorXd stretch(double strain) const {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * elastic->nodeCount()));
    for (std::size_t n = 0; n < elastic->nodeCount(); ++n) q[static_cast<Eigen::Index>(6 * n)] = strain * elastic->nodePositions()[n][0];
    return q;
  }
};

std::vector<std::size_t> allElements(const FractureModel& m) {
  std::vector<std::size_t> e(m.elementCount());
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = k;
  return e;
}

}  // namespace

TEST(InterfaceContacts, ElasticOnesNeverDamageAndKeepTheElasticStiffness) {
  const Beam b;
  core::CslParameters csl;
  csl.alpha = 0.266;
  csl.kc = 6.5e9;  // the value these tests were written with (the run default is 0.26 E_c = 7.566e9)
  FractureModel elasticEdge(*b.elastic, csl, {}, InterfaceContacts::Elastic);
  FractureModel damagingEdge(*b.elastic, csl, {}, InterfaceContacts::Damaging);
  std::size_t interfaceContacts = 0;
  for (std::size_t k = 0; k < elasticEdge.contactCount(); ++k) {
    EXPECT_EQ(elasticEdge.staysElastic(k), b.elastic->touchesInterface(k)) << "contact " << k;
    EXPECT_FALSE(damagingEdge.staysElastic(k));
    if (b.elastic->touchesInterface(k)) ++interfaceContacts;
  }
  ASSERT_GT(interfaceContacts, 20u);
  // Every interface contact joins a grain to an interface particle (interface-interface ones are removed).
  for (std::size_t k = 0; k < b.band.facets.size(); ++k)
    if (b.elastic->touchesInterface(k)) {
      const int kinds = static_cast<int>(b.band.generators.kinds[static_cast<std::size_t>(b.band.facets[k].first)]) +
                        static_cast<int>(b.band.generators.kinds[static_cast<std::size_t>(b.band.facets[k].second)]);
      EXPECT_TRUE(kinds == static_cast<int>(core::GeneratorKind::InterfaceNode) ||
                  kinds == static_cast<int>(core::GeneratorKind::InterfaceNode) + static_cast<int>(core::GeneratorKind::SurfaceNode))
          << "contact " << k;
    }

  // 1e-3 along x: about 10 times the strain at the tensile strength.
  const Eigen::VectorXd q = b.stretch(1e-3);
  const auto elements = allElements(elasticEdge);
  for (FractureModel* m : {&elasticEdge, &damagingEdge}) {
    m->setStiffnessKind(StiffnessKind::Tangent);
    m->updateTrial(q, elements);
  }
  std::size_t damagedInterface = 0, damagedBulk = 0;
  for (std::size_t k = 0; k < elasticEdge.contactCount(); ++k) {
    const bool edge = b.elastic->touchesInterface(k);
    if (edge) {
      EXPECT_EQ(elasticEdge.trial(k).damage, 0.0) << "contact " << k;
      if (damagingEdge.trial(k).damage > 0.5) ++damagedInterface;
      // Elastic: the undamaged stiffness A l B^T E_0 diag(1, a, a) B, also for the tangent.
      EXPECT_LT((elasticEdge.elementStiffness(k) - b.elastic->elementStiffness(k)).norm(), 1e-12 * b.elastic->elementStiffness(k).norm())
          << "contact " << k;
    } else {
      EXPECT_EQ(elasticEdge.trial(k).damage, damagingEdge.trial(k).damage) << "contact " << k;
      if (elasticEdge.trial(k).damage > 0.5) ++damagedBulk;
    }
  }
  // The stretch damages most contacts along x, interface ones included when they may damage.
  EXPECT_GT(damagedBulk, 50u);
  EXPECT_GT(damagedInterface, interfaceContacts / 4);
  // The elastic interface contacts store energy and dissipate none; the damaging ones dissipate.
  double dissipatedAtEdge = 0, elasticAtEdge = 0;
  for (std::size_t k = 0; k < elasticEdge.contactCount(); ++k)
    if (b.elastic->touchesInterface(k)) {
      const EnergySums e = elasticEdge.elementEnergies(q, k), d = damagingEdge.elementEnergies(q, k);
      EXPECT_EQ(e.dissipated, 0.0);
      EXPECT_GE(e.elastic, d.elastic);
      dissipatedAtEdge += d.dissipated;
      elasticAtEdge += e.elastic;
    }
  EXPECT_GT(dissipatedAtEdge, 0.0);
  EXPECT_GT(elasticAtEdge, 0.0);
}
