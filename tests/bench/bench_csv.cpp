// CSV speed: FlexNav's table reader and row writer against the reader and writer they replaced
// (a line and field at a time through std::stringstream and strtod; one printf-formatted string
// per row), on tables of the two sizes users feed it: a BROAD trial (57,000 rows x 15 columns,
// what `flexnav orient` reads) and a 120 s chain of 32 sensors at 100 Hz (384,000 rows x 11,
// what `flexnav shape` reads). Generated, seeded, with the real files' number formats.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/files/csv_rows.h"
#include "io/files/csv_table.h"
#include "io/files/text_format.h"

namespace {

std::string broadTable(int rows) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::string text = "# a BROAD-shaped trial\nt,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,opt_qw,opt_qx,opt_qy,opt_qz,movement\n";
  for (int r = 0; r < rows; ++r) {
    text += flexnav::formatted("%.7g", r * 0.0035);
    for (int c = 0; c < 13; ++c) text += flexnav::formatted(",%.7g", n(rng) * (c < 3 ? 0.5 : c < 6 ? 5.0 : c < 9 ? 30.0 : 0.5));
    text += r % 3 ? ",1\n" : ",0\n";
  }
  return text;
}

std::string chainTable(int rows) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  std::string text = "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz\n";
  for (int r = 0; r < rows; ++r) {
    text += flexnav::formatted("%.6f,%d", (r / 32) * 0.01, r % 32);
    for (int c = 0; c < 9; ++c) text += flexnav::formatted(",%.7g", n(rng) * (c < 3 ? 5.0 : c < 6 ? 0.5 : 30.0));
    text += "\n";
  }
  return text;
}

const std::string& table(int which) {
  static const std::string broad = broadTable(57000), chain = chainTable(384000);
  return which == 0 ? broad : chain;
}

// The reader CsvTable replaced: a stringstream per line, a string per field, strtod.
std::vector<std::vector<double>> readLineByLine(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::stringstream in(text);
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    std::string field;
    std::vector<double> row;
    while (std::getline(fields, field, ',')) row.push_back(std::strtod(field.c_str(), nullptr));
    if (header) rows.push_back(std::move(row));
    header = true;
  }
  return rows;
}

void BM_CsvTableParse(benchmark::State& state) {
  const std::string& text = table(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(flexnav::CsvTable::parse(text, "bench.csv").rows());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_LineByLineBaseline(benchmark::State& state) {
  const std::string& text = table(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(readLineByLine(text).size());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

// `orient`'s output: t and a quaternion per row.
constexpr int kQuaternionRows = 57000;

void BM_CsvRowsWrite(benchmark::State& state) {
  for (auto _ : state) {
    flexnav::CsvRows rows("t,qw,qx,qy,qz", kQuaternionRows);
    for (int r = 0; r < kQuaternionRows; ++r)
      rows.fixed(r * 0.0035, 6).fixed(0.7071 + r * 1e-9, 9).fixed(0.01, 9).fixed(-0.02, 9).fixed(0.7071, 9).endRow();
    benchmark::DoNotOptimize(rows.str().size());
  }
}

void BM_PrintfRowsBaseline(benchmark::State& state) {
  for (auto _ : state) {
    std::ostringstream out;
    out << "t,qw,qx,qy,qz\n";
    for (int r = 0; r < kQuaternionRows; ++r)
      out << flexnav::formatted("%.6f,%.9f,%.9f,%.9f,%.9f\n", r * 0.0035, 0.7071 + r * 1e-9, 0.01, -0.02, 0.7071);
    benchmark::DoNotOptimize(out.str().size());
  }
}

}  // namespace

// range(0): 0 = the BROAD trial, 1 = the 120 s chain.
BENCHMARK(BM_CsvTableParse)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LineByLineBaseline)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CsvRowsWrite)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PrintfRowsBaseline)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
