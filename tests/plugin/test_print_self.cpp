// Every vtkFlexNav* class prints each of its properties as "Name: value", as VTK classes do: the
// properties are read from the class's header (its vtkSet macros), so that one added later and
// not printed fails here too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include "vtkFlexNavCenterlineTube.h"
#include "vtkFlexNavDeviceSource.h"
#include "vtkFlexNavMeshReader.h"
#include "vtkFlexNavPlanDistance.h"
#include "vtkFlexNavPlanReader.h"
#include "vtkFlexNavRecordingReader.h"
#include "vtkFlexNavTransformFilter.h"

namespace {

const std::filesystem::path kModule = std::filesystem::path(FLEXNAV_SOURCE_DIR) / "plugin/module";

std::vector<std::string> propertiesSetIn(const std::string& class_name) {
  std::ifstream header(kModule / (class_name + ".h"));
  std::stringstream text;
  text << header.rdbuf();
  const std::string s = text.str();
  const std::regex set_macro(R"(vtkSet\w*Macro\((\w+))");
  std::vector<std::string> names;
  for (std::sregex_iterator it(s.begin(), s.end(), set_macro), end; it != end; ++it) names.push_back((*it)[1]);
  return names;
}

template <class T>
std::string printed(T* object) {
  std::ostringstream out;
  object->Print(out);
  return out.str();
}

template <class T>
std::string printed() {
  vtkNew<T> object;
  return printed(object.Get());
}

struct Printout {
  std::string class_name, text;
  size_t properties;
};

std::vector<Printout> everyClass() {
  return {{"vtkFlexNavCenterlineTube", printed<vtkFlexNavCenterlineTube>(), 3},
          {"vtkFlexNavDeviceSource", printed<vtkFlexNavDeviceSource>(), 8},
          {"vtkFlexNavMeshReader", printed<vtkFlexNavMeshReader>(), 1},
          {"vtkFlexNavPlanDistance", printed<vtkFlexNavPlanDistance>(), 0},
          {"vtkFlexNavPlanReader", printed<vtkFlexNavPlanReader>(), 1},
          {"vtkFlexNavRecordingReader", printed<vtkFlexNavRecordingReader>(), 6},
          {"vtkFlexNavTransformFilter", printed<vtkFlexNavTransformFilter>(), 2}};
}

}  // namespace

TEST(PrintSelf, EveryClassOfTheModuleIsHere) {
  std::set<std::string> headers, here;
  for (const auto& entry : std::filesystem::directory_iterator(kModule)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("vtkFlexNav", 0) == 0 && entry.path().extension() == ".h") headers.insert(entry.path().stem().string());
  }
  for (const Printout& p : everyClass()) here.insert(p.class_name);
  EXPECT_EQ(headers.size(), 7u);
  EXPECT_EQ(headers, here);
}

TEST(PrintSelf, EveryClassPrintsEachOfItsProperties) {
  for (const Printout& p : everyClass()) {
    const std::vector<std::string> names = propertiesSetIn(p.class_name);
    EXPECT_EQ(names.size(), p.properties) << p.class_name;
    EXPECT_NE(p.text.find(p.class_name), std::string::npos) << p.text;
    for (const std::string& name : names)
      EXPECT_NE(p.text.find("\n  " + name + ": "), std::string::npos) << p.class_name << " does not print " << name << ":\n" << p.text;
  }
}

TEST(PrintSelf, PlanDistancePrintsItsPlan) {
  vtkNew<vtkFlexNavPlanDistance> distance;
  EXPECT_NE(printed(distance.Get()).find("\n  Plan: (none)\n"), std::string::npos) << printed(distance.Get());
  vtkNew<vtkPolyData> plan;
  distance->SetInputData(1, plan);
  EXPECT_NE(printed(distance.Get()).find("\n  Plan: vtkTrivialProducer\n"), std::string::npos) << printed(distance.Get());
}

TEST(PrintSelf, PropertiesPrintTheirValues) {
  vtkNew<vtkFlexNavCenterlineTube> tube;
  tube->SetRadius(4.5);
  tube->SetNumberOfSides(12);
  EXPECT_NE(printed(tube.Get()).find("\n  Radius: 4.5 mm\n  NumberOfSides: 12\n"), std::string::npos) << printed(tube.Get());
  vtkNew<vtkFlexNavRecordingReader> reader;
  reader->SetInstrumentFile("demo_colonoscope.json");
  EXPECT_NE(printed(reader.Get()).find("\n  InstrumentFile: demo_colonoscope.json\n"), std::string::npos) << printed(reader.Get());
}
