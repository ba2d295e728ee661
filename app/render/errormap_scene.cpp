#include "app/render/errormap_scene.h"

#include "io/pattern_sheet.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <cmath>

namespace sf::render {

using namespace io;  // the sheets, colours and writers drawn here are io's

void addErrorMapScene(vtkRenderer* renderer, vtkPolyData* poly, double threshold) {
  poly->GetPointData()->SetActiveScalars("defect_deg_per_m2");
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(poly);
  normals->SplittingOff();

  // The sheet's colour scale: log10 from the threshold to 10^5 times it.
  vtkNew<vtkLookupTable> lut;
  lut->SetScaleToLog10();
  lut->SetRange(threshold, threshold * 1e5);
  lut->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    const Rgb c = errorColour(threshold * std::pow(10.0, 5.0 * (i + 0.5) / 256), threshold);
    lut->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  }
  lut->SetBelowRangeColor(120 / 255.0, 200 / 255.0, 120 / 255.0, 1);
  lut->UseBelowRangeColorOn();
  lut->Build();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->SetScalarModeToUsePointData();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToGouraud();

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("D(V) deg/m2");
  bar->SetNumberOfLabels(6);
  bar->SetLabelFormat("%.0e");
  bar->GetTitleTextProperty()->SetColor(0, 0, 0);
  bar->GetLabelTextProperty()->SetColor(0, 0, 0);
  bar->SetPosition(0.86, 0.1);
  bar->SetWidth(0.12);
  bar->SetHeight(0.8);

  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  renderer->AddActor2D(bar);
  // World frame (view_frame.h): x right, y away from the front viewer, z up.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -1, 0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->Azimuth(-35);
  camera->Elevation(20);
  renderer->ResetCamera();
  camera->Zoom(1.1);

}

}  // namespace sf::render
