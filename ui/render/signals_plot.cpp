#include "ui/render/signals_plot.h"

#include <stdexcept>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "ui/render/window_capture.h"

namespace flexnav {

namespace {

constexpr double kBackground[3] = {1.0, 1.0, 1.0};
constexpr unsigned char kColours[3][3] = {{214, 39, 40}, {44, 160, 44}, {31, 119, 180}};  // x, y, z (and truth, estimate)

struct Series {
  std::string name;
  std::vector<double> values;
};

vtkSmartPointer<vtkTable> tableOf(const std::string& x_name, const std::vector<double>& x, const std::vector<Series>& ys) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkFloatArray> xs;
  xs->SetName(x_name.c_str());
  table->AddColumn(xs);
  for (const Series& s : ys) {
    vtkNew<vtkFloatArray> column;
    column->SetName(s.name.c_str());
    table->AddColumn(column);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(x.size()));
  for (size_t r = 0; r < x.size(); ++r) {
    table->SetValue(r, 0, x[r]);
    for (size_t c = 0; c < ys.size(); ++c) table->SetValue(r, c + 1, ys[c].values[r]);
  }
  return table;
}

void drawLines(vtkChartXY* chart, vtkTable* table, const std::string& title, const std::string& x_title,
               const std::string& y_title) {
  for (vtkIdType c = 1; c < table->GetNumberOfColumns(); ++c) {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, c);
    const unsigned char* rgb = kColours[(c - 1) % 3];
    line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    line->SetWidth(1.5);
  }
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(x_title);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(y_title);
  chart->SetShowLegend(true);
}

std::vector<Series> axesOf(const std::vector<ImuSample>& samples, Eigen::Vector3d ImuSample::*member, const std::string& unit) {
  std::vector<Series> series{{"x " + unit, {}}, {"y " + unit, {}}, {"z " + unit, {}}};
  for (const ImuSample& s : samples)
    for (int k = 0; k < 3; ++k) series[k].values.push_back((s.*member)[k]);
  return series;
}

// The two axes across which the trajectory spreads most: the view that shows its shape.
std::pair<int, int> widestAxes(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d low = points.front(), high = points.front();
  for (const Eigen::Vector3d& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Eigen::Vector3d extent = high - low;
  int narrowest = 0;
  extent.minCoeff(&narrowest);
  return {(narrowest + 1) % 3, (narrowest + 2) % 3};
}

}  // namespace

std::string signalsPlotPng(const SignalsPlotData& data, int width, int height) {
  if (data.samples.empty() || data.trajectory_mm.empty() || data.trajectory_mm.size() != data.true_trajectory_mm.size())
    throw std::runtime_error("the signals plot needs samples and a trajectory with its truth");
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  vtkNew<vtkChartMatrix> matrix;
  matrix->SetSize(vtkVector2i(2, 2));
  matrix->SetGutter(vtkVector2f(70.0f, 90.0f));  // room for each chart's title and axis labels
  view->GetScene()->AddItem(matrix);

  std::vector<double> t;
  for (const ImuSample& s : data.samples) t.push_back(s.t_s);
  const auto accel = tableOf("t", t, axesOf(data.samples, &ImuSample::accel_mps2, "(m/s^2)"));
  const auto gyro = tableOf("t", t, axesOf(data.samples, &ImuSample::gyro_radps, "(rad/s)"));
  drawLines(vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, 1))), accel, data.title + ": accelerometer", "t (s)", "m/s^2");
  drawLines(vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(1, 1))), gyro, data.title + ": gyroscope", "t (s)", "rad/s");

  const auto [u, v] = widestAxes(data.true_trajectory_mm);
  const char* names = "xyz";
  std::vector<Series> along{{"estimated", {}}, {"true", {}}};
  std::vector<double> true_u;
  for (size_t i = 0; i < data.trajectory_mm.size(); ++i) {
    along[0].values.push_back(data.trajectory_mm[i][u]);
    true_u.push_back(data.true_trajectory_mm[i][u]);
  }
  // The estimate and the truth each as a path in the plane: two tables, each its own x.
  vtkChartXY* path = vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, 0)));
  std::vector<Series> estimated_v{{"estimated", {}}}, true_v{{"true", {}}};
  for (size_t i = 0; i < data.trajectory_mm.size(); ++i) {
    estimated_v[0].values.push_back(data.trajectory_mm[i][v]);
    true_v[0].values.push_back(data.true_trajectory_mm[i][v]);
  }
  const auto estimated = tableOf(std::string(1, names[u]), along[0].values, estimated_v);
  const auto truth = tableOf(std::string(1, names[u]) + " ", true_u, true_v);
  drawLines(path, truth, data.title + ": trajectory (blue: reconstructed, green: true)",
            std::string(1, names[u]) + " (mm)", std::string(1, names[v]) + " (mm)");
  path->GetPlot(0)->SetColor(kColours[1][0], kColours[1][1], kColours[1][2], 255);
  vtkPlot* line = path->AddPlot(vtkChart::LINE);
  line->SetInputData(estimated, 0, 1);
  line->SetColor(kColours[2][0], kColours[2][1], kColours[2][2], 255);
  line->SetWidth(1.5);

  std::vector<Series> deviation{{"error (mm)", {}}};
  for (size_t i = 0; i < data.trajectory_mm.size(); ++i)
    deviation[0].values.push_back((data.trajectory_mm[i] - data.true_trajectory_mm[i]).norm());
  drawLines(vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(1, 0))), tableOf("t", data.trajectory_t_s, deviation),
            data.title + ": position error against the truth", "t (s)", "mm");

  view->GetRenderWindow()->Render();
  const WindowPng png = windowPng(view->GetRenderWindow(), kBackground);
  if (png.lit < 1000) throw std::runtime_error("the signals plot rendered blank");
  return png.bytes;
}

}  // namespace flexnav
