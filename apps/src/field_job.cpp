#include "field_job.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "mesofrac/input/input_error.hpp"
#include "mesofrac/input/schema.hpp"
#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/xdmf_writer.hpp"
#include "mesofrac/core/stopwatch.hpp"
#include "mesofrac/run/field_library_file.hpp"
#include "mesofrac/stochastic/distribution_io.hpp"
#include "mesofrac/stochastic/eole_evaluator.hpp"
#include "mesofrac/stochastic/nataf.hpp"
#include "output_files.hpp"
#include "points_file.hpp"

namespace mesofrac::app {

namespace {


std::string realizationName(int r) {
  std::ostringstream s;
  s << "realization_" << std::setw(4) << std::setfill('0') << r;
  return s.str();
}

// The points this rank evaluates: whole blocks of EoleEvaluator::kBlockSize, so that every point
// is computed with the same arithmetic on any number of ranks.
struct PointRange {
  std::size_t begin = 0, end = 0;
};
PointRange localRange(std::size_t total, const MpiContext& mpi) {
  const std::size_t block = stochastic::EoleEvaluator::kBlockSize;
  const std::size_t blocks = (total + block - 1) / block;
  PointRange r;
  r.begin = std::min(total, blocks * static_cast<std::size_t>(mpi.rank) / static_cast<std::size_t>(mpi.size) * block);
  r.end = std::min(total, blocks * static_cast<std::size_t>(mpi.rank + 1) / static_cast<std::size_t>(mpi.size) * block);
  return r;
}

std::vector<std::array<double, 3>> gridPoints(const stochastic::RegularGrid& g, PointRange range) {
  std::vector<std::array<double, 3>> p;
  p.reserve(range.end - range.begin);
  for (std::size_t n = range.begin; n < range.end; ++n) p.push_back(g.node(n));
  return p;
}

// Gathers one column of locally evaluated values to rank 0, in global point order.
std::vector<double> gatherColumn(const double* local, std::size_t count, std::size_t total, const MpiContext& mpi) {
  std::vector<int> counts(static_cast<std::size_t>(mpi.size)), displs(static_cast<std::size_t>(mpi.size));
  const int mine = static_cast<int>(count);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, mpi.comm);
  std::vector<double> all(mpi.root() ? total : 0);
  if (mpi.root())
    for (int r = 1; r < mpi.size; ++r) displs[static_cast<std::size_t>(r)] = displs[static_cast<std::size_t>(r - 1)] + counts[static_cast<std::size_t>(r - 1)];
  MPI_Gatherv(local, mine, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, mpi.comm);
  return all;
}

}  // namespace

int runFieldJob(const run::FieldJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log) {
  const core::Stopwatch start;
  // A result that cannot be written is an input error, found before any work.
  requireWritableDirectory(job.output.file, effective.name() + "/Output/File", mpi);
  const bool onGrid = job.evaluation.kind != run::EvaluationSpec::Kind::PointsFile;

  // Points first: a bad points file is an input error and must stop before any work.
  std::vector<std::array<double, 3>> filePoints;
  std::size_t totalPoints = 0;
  if (onGrid) {
    totalPoints = job.evaluation.grid.nodeCount();
  } else {
    std::string error;
    if (mpi.root()) {
      try {
        filePoints = readPointsFile(job.evaluation.pointsFile, job.evaluation.pointsDataset,
                                    effective.name() + "/Evaluation/Points File");
      } catch (const input::InputError& e) {
        error = e.what();
      }
    }
    mpi.broadcast(error);
    if (!error.empty()) throw input::InputError::verbatim(error);
    unsigned long long n = filePoints.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, mpi.comm);
    filePoints.resize(n);
    MPI_Bcast(filePoints.data(), static_cast<int>(3 * n), MPI_DOUBLE, 0, mpi.comm);
    totalPoints = n;
  }

  // The library: every rank builds the same one from the seed (cheaper than broadcasting it).
  const run::BuiltFieldLibrary built = run::buildFieldLibrary(job);
  const stochastic::FieldLibrary& library = built.library;
  const stochastic::LengthScaleFit& fit = built.fit;
  const double lengthScale = built.lengthScale;
  const double setupSeconds = built.seconds;
  if (mpi.root())
    log << "mesofrac field: Nataf: max |rho_H - exp(-(d/l_c)^2)| = " << std::setprecision(3) << fit.maxErrorBefore
        << (job.fitNatafLength ? " -> " + std::to_string(fit.maxErrorAfter) + " with Gaussian lengths " +
                                     std::to_string(lengthScale) + " l_c"
                               : std::string(" (Nataf Correction: None)"))
        << "\n";
  const auto& dec = library.decomposition();
  if (mpi.root()) {
    const auto used = dec.usedAxisModes();
    log << "mesofrac field: grid " << job.field.grid.counts[0] << " x " << job.field.grid.counts[1] << " x "
        << job.field.grid.counts[2] << ", " << dec.modeCount() << " modes (1-D modes " << used[0] << "/" << used[1]
        << "/" << used[2] << "), " << std::setprecision(6) << 100 * dec.retainedTraceFraction()
        << " % of the trace; " << library.realizationCount() << " realizations, annealed modes "
        << library.annealedModeCount();
    if (library.annealedModeCount() > 0)
      log << " (spurious correlation rms " << library.annealingReport().before.rms << " -> "
          << library.annealingReport().after.rms << ", max " << library.annealingReport().after.max << ")";
    log << "; set-up " << std::setprecision(3) << setupSeconds << " s\n";
  }

  // Evaluate this rank's points.
  const core::Stopwatch evalStart;
  const PointRange range = localRange(totalPoints, mpi);
  const std::vector<std::array<double, 3>> localPoints =
      onGrid ? gridPoints(job.evaluation.grid, range)
             : std::vector<std::array<double, 3>>(filePoints.begin() + static_cast<std::ptrdiff_t>(range.begin),
                                                  filePoints.begin() + static_cast<std::ptrdiff_t>(range.end));
  const auto evaluated = static_cast<Eigen::Index>(job.evaluation.realizations.size());
  Eigen::MatrixXd coefficients(static_cast<Eigen::Index>(dec.modeCount()), evaluated);
  for (Eigen::Index r = 0; r < evaluated; ++r)
    coefficients.col(r) = library.coefficients().col(job.evaluation.realizations[static_cast<std::size_t>(r)]);
  const stochastic::EoleEvaluator evaluator(dec, job.normalizeVariance);
  Eigen::MatrixXd gaussian = localPoints.empty() ? Eigen::MatrixXd(0, evaluated) : evaluator.evaluate(localPoints, coefficients);
  Eigen::VectorXd variance = localPoints.empty() ? Eigen::VectorXd(0) : evaluator.variance(localPoints);
  Eigen::MatrixXd transformed(gaussian.rows(), gaussian.cols());
  for (Eigen::Index i = 0; i < gaussian.size(); ++i) transformed.data()[i] = job.marginal->fromStandardNormal(gaussian.data()[i]);
  const double evalSeconds = evalStart.seconds();
  double maxEvalSeconds = 0;
  MPI_Reduce(&evalSeconds, &maxEvalSeconds, 1, MPI_DOUBLE, MPI_MAX, 0, mpi.comm);

  // Gather and write on rank 0; the files appear only when complete.
  const core::Stopwatch writeStart;
  const std::size_t local = localPoints.size();
  std::vector<std::vector<double>> g(static_cast<std::size_t>(evaluated)), h(static_cast<std::size_t>(evaluated));
  for (Eigen::Index r = 0; r < evaluated; ++r) {
    g[static_cast<std::size_t>(r)] = gatherColumn(gaussian.col(r).data(), local, totalPoints, mpi);
    h[static_cast<std::size_t>(r)] = gatherColumn(transformed.col(r).data(), local, totalPoints, mpi);
  }
  const std::vector<double> v = gatherColumn(variance.data(), local, totalPoints, mpi);
  if (mpi.root()) {
    const std::string xdmfName = fileStem(job.output.file) + ".xdmf";
    io::AtomicOutput output({job.output.file, xdmfName});
    {
      io::Hdf5File file(output.temporaryName(0), io::Hdf5File::Mode::Create);
      run::writeFieldLibrary(file, effective, job, built);
      std::vector<std::int64_t> indices(job.evaluation.realizations.begin(), job.evaluation.realizations.end());
      file.writeInt64s("/evaluation/realizations", indices);
      std::vector<std::size_t> shape{totalPoints};
      if (onGrid) {
        const auto& eg = job.evaluation.grid;
        file.writeDoubles("/evaluation/grid/origin", std::vector<double>(eg.origin.begin(), eg.origin.end()));
        file.writeDoubles("/evaluation/grid/spacing", std::vector<double>(eg.spacing.begin(), eg.spacing.end()));
        file.writeInt64s("/evaluation/grid/counts", std::vector<std::int64_t>(eg.counts.begin(), eg.counts.end()));
        shape = {static_cast<std::size_t>(eg.counts[2]), static_cast<std::size_t>(eg.counts[1]),
                 static_cast<std::size_t>(eg.counts[0])};
        file.writeAttribute("/evaluation", "points", std::string("grid"));
      } else {
        std::vector<double> flat;
        for (const auto& p : filePoints) flat.insert(flat.end(), p.begin(), p.end());
        file.writeDoubles("/evaluation/points", flat.data(), {totalPoints, 3});
        file.writeAttribute("/evaluation", "points", std::string("file"));
        file.writeAttribute("/evaluation", "points file", job.evaluation.pointsFile);
      }
      file.writeDoubles("/evaluation/eole_variance", v.data(), shape);
      for (std::size_t r = 0; r < g.size(); ++r) {
        const std::string name = realizationName(job.evaluation.realizations[r]);
        file.writeDoubles("/evaluation/gaussian/" + name, g[r].data(), shape);
        file.writeDoubles("/evaluation/transformed/" + name, h[r].data(), shape);
      }
      file.writeAttribute("/evaluation", "normalized variance", static_cast<std::int64_t>(job.normalizeVariance));
      file.writeAttribute("/evaluation", "ranks", static_cast<std::int64_t>(mpi.size));
      file.writeDoubles("/timers/seconds", std::vector<double>{setupSeconds, maxEvalSeconds, writeStart.seconds()});
      file.writeAttribute("/timers/seconds", "entries", std::string("library set-up, evaluation (max over ranks), writing"));
      file.close();
    }
    std::vector<io::XdmfAttribute> attributes{{"eole_variance", "/evaluation/eole_variance"}};
    for (int r : job.evaluation.realizations) {
      attributes.push_back({"gaussian_" + std::to_string(r), "/evaluation/gaussian/" + realizationName(r)});
      attributes.push_back({"H_" + std::to_string(r), "/evaluation/transformed/" + realizationName(r)});
    }
    if (onGrid) {
      io::XdmfRegularGrid grid;
      grid.name = "field";
      for (std::size_t d = 0; d < 3; ++d) {
        grid.origin[d] = job.evaluation.grid.origin[d];
        grid.spacing[d] = job.evaluation.grid.spacing[d];
        grid.counts[d] = static_cast<std::size_t>(job.evaluation.grid.counts[d]);
      }
      grid.attributes = attributes;
      io::writeXdmf(output.temporaryName(1), job.output.file, {grid}, {});
    } else {
      io::XdmfPointCloud cloud{"field points", "/evaluation/points", totalPoints, attributes};
      io::writeXdmf(output.temporaryName(1), job.output.file, {}, {cloud});
    }
    output.commit();
    log << "mesofrac field: " << totalPoints << " points x " << evaluated << " realizations on " << mpi.size
        << " rank(s): evaluation " << std::setprecision(3) << maxEvalSeconds << " s; wrote " << job.output.file << " and "
        << xdmfName << " (total " << start.seconds() << " s)\n";
    if (job.output.plot) deferPlot(job.output.file, fileStem(job.output.file) + "_slice.png", job.output.plotSliceZ, log);
  }
  return 0;
}

}  // namespace mesofrac::app
