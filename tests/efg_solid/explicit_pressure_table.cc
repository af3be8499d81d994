// The pressure-table round trip (issue 6): meshfrac with Loading/Model =
// pressure table applies the table's wall pressure. A table that holds the
// ramp p(t) = p0 min(t/T, 1) at every station (nodes at t = 0, T and the end
// time, so that its bilinear interpolation is exact) must give the same run
// as Loading/Model = constant pressure with Ramp time = T: the external work
// and the gauge's hoop strain agree at every output row to round-off (1e-9
// of their largest value; the two models evaluate p0 t / T in different
// orders of operations). A sanity check that the pressure acts at all: the
// external work at the end is positive and the hoop strain reaches the
// quasi-static order p0 R / (E h).

#include "explicit_test_tools.h"
#include "tests.h"

#include <cmath>

namespace
{
  std::string
  replace(std::string text, const std::string &from, const std::string &to)
  {
    return text.replace(text.find(from), from.size(), to);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double      p0 = 2e6, ramp = 10e-6, end_time = 20e-6;
  const std::string constant = meshfrac_test::tube_section_input(
    p0, "elastic", end_time, "fixed ends", ramp);
  meshfrac_test::run_meshfrac(constant);
  const auto statistics_a = meshfrac_test::read_csv("result/statistics.csv");
  const auto gauges_a     = meshfrac_test::read_csv("result/gauges.csv");

  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ofstream table("ramp_table.txt");
      table << std::setprecision(17)
            << "# p = p0 min(t/T, 1) at both ends of the tube\n"
            << "meshfrac-pressure-history 1\n"
            << "stations 2 0 0.01\n"
            << "times 3\n"
            << "0 0 0\n"
            << ramp << ' ' << p0 << ' ' << p0 << '\n'
            << end_time << ' ' << p0 << ' ' << p0 << '\n';
    }
  MPI_Barrier(MPI_COMM_WORLD);
  // Pressure = 0: only the table can load the tube.
  meshfrac_test::run_meshfrac(replace(
    replace(constant,
            "set Model = constant pressure\n",
            "set Model = pressure table\n  set Table file = ramp_table.txt\n"),
    "set Pressure = 2000000\n",
    "set Pressure = 0\n"));
  const auto statistics_b = meshfrac_test::read_csv("result/statistics.csv");
  const auto gauges_b     = meshfrac_test::read_csv("result/gauges.csv");

  // Columns: statistics.csv time,...,external_work is column 6; gauges.csv
  // time, mid.
  const auto largest_difference = [](const std::vector<double> &a,
                                     const std::vector<double> &b) {
    double difference = 0, scale = 0;
    for (unsigned int i = 0; i < std::min(a.size(), b.size()); ++i)
      {
        difference = meshfrac_test::nan_max(difference, std::abs(a[i] - b[i]));
        scale      = meshfrac_test::nan_max(scale, std::abs(a[i]));
      }
    return a.size() == b.size() && scale > 0 ? difference / scale : 1.;
  };
  const double work_difference =
    largest_difference(statistics_a[6], statistics_b[6]);
  const double strain_difference = largest_difference(gauges_a[1], gauges_b[1]);
  const double R = 0.5 * 0.0413 - 0.5 * 0.00089, h = 0.00089;
  const double strain_scale = p0 * R / (69e9 * h);
  double       peak_strain  = 0;
  for (const double strain : gauges_b[1])
    peak_strain = meshfrac_test::nan_max(peak_strain, strain);

  log << "rows: " << statistics_a[0].size() << " and " << statistics_b[0].size()
      << '\n';
  log.check(work_difference < 1e-9,
            "table and constant-pressure ramp: same external work");
  log.check(strain_difference < 1e-9,
            "table and constant-pressure ramp: same hoop strain");
  log.check(statistics_b[6].back() > 0,
            "the table's pressure does work on the tube");
  log << "peak hoop strain / (p0 R / (E h)): " << std::setprecision(2)
      << peak_strain / strain_scale << '\n';
  log.check(peak_strain > 0.5 * strain_scale &&
              peak_strain < 2.5 * strain_scale,
            "hoop strain of the order p0 R / (E h)");
  return log.status();
}
