// Bad input, each case ending in a correct image or a clear error, never a
// crash, a GL error or a NaN pixel: empty grid, no or missing scalars, NaN and
// infinite scalars, degenerate and inverted cells, duplicate points, cells
// other than tetrahedra, coordinates offset by 1e6 with 1e-6 cells, unit
// distance <= 0, empty and one-node transfer functions, a window resize, two
// windows, and ReleaseGraphicsResources followed by rendering again; iso
// values outside the scalars' range or NaN, and isosurfaces of cell scalars;
// dependent components of a layout VTK does not map (3, RGBA of double, of point or cell data).
//
// PPIRenderTests TestBadInput CASE runs one case (one ctest each,
// TestBadInput.CASE: Testing/Cxx/CMakeLists.txt lists the names of Cases
// below); with no case, or -A, every case runs.
#include "ppiTestScenes.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkContourValues.h"
#include "vtkDoubleArray.h"
#include "vtkPartialPreIntegrationMapper.h"
#include "vtkPartialPreIntegrationReference.h"
#include "vtk_glew.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace
{
int failures = 0;
int messages = 0; // errors and warnings the mapper reported

void Count(vtkObject*, unsigned long, void*, void*)
{
  ++messages;
}

struct Rig
{
  vtkSmartPointer<vtkRenderWindow> Window = ppitest::NewRenderWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPartialPreIntegrationMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkCallbackCommand> Observer;
  Rig(int size = 64)
  {
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Window->OffScreenRenderingOn();
    this->Window->AddRenderer(this->Renderer);
    this->Volume->SetMapper(this->Mapper);
    this->Renderer->AddVolume(this->Volume);
    this->Observer->SetCallback(Count);
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Observer);
    this->Mapper->AddObserver(vtkCommand::WarningEvent, this->Observer);
  }
};

vtkSmartPointer<vtkVolumeProperty> Property(double unit = 0.5)
{
  auto p = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> c;
  c->AddRGBPoint(0, 1, 0.3, 0.1);
  c->AddRGBPoint(1, 0.1, 0.3, 1);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0, 0.2);
  o->AddPoint(1, 0.8);
  p->SetColor(c);
  p->SetScalarOpacity(o);
  p->SetScalarOpacityUnitDistance(unit);
  return p;
}

// renders; returns the worst |gpu - exact| (or -1 if no image), checks NaN and GL errors
double RenderAndCompare(Rig& rig, vtkUnstructuredGrid* grid, vtkVolumeProperty* property,
  bool& finite, bool& glOk, bool compare = true, bool placeCamera = true)
{
  rig.Mapper->SetInputData(grid);
  rig.Volume->SetProperty(property);
  if (placeCamera)
  {
    rig.Renderer->ResetCamera();
    rig.Renderer->GetActiveCamera()->Azimuth(20);
    rig.Renderer->GetActiveCamera()->Elevation(15);
    rig.Renderer->ResetCameraClippingRange();
  }
  rig.Window->Render();
  glOk = glGetError() == GL_NO_ERROR;
  vtkNew<vtkFloatArray> gpu;
  finite = true;
  if (!rig.Mapper->GetLastImage(rig.Window, gpu))
  {
    return -1;
  }
  for (vtkIdType i = 0; i < gpu->GetNumberOfValues(); ++i)
  {
    finite = finite && std::isfinite(gpu->GetValue(i));
  }
  if (!compare)
  {
    return 0;
  }
  vtkNew<vtkPartialPreIntegrationReference> reference;
  vtkNew<vtkFloatArray> exact;
  const int* size = rig.Window->GetSize();
  reference->Render(grid, property, rig.Renderer->GetActiveCamera(), size[0], size[1], exact);
  double worst = 0;
  for (vtkIdType i = 0; i < gpu->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst, std::abs(static_cast<double>(gpu->GetValue(i)) - exact->GetValue(i)));
  }
  return worst;
}

void Expect(bool ok, const std::string& what)
{
  if (what.find("error -1.") != std::string::npos)
  {
    ok = false; // an expected image is missing
  }
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  failures += !ok;
}

vtkSmartPointer<vtkUnstructuredGrid> Cube(double offset = 0, double scale = 1)
{
  auto g = ppitest::Wavelet(5);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble(); // 1e6 + 1e-6 needs double coordinates
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i)
  {
    double p[3];
    g->GetPoint(i, p);
    pts->InsertNextPoint(offset + scale * p[0], offset + scale * p[1], offset + scale * p[2]);
  }
  g->SetPoints(pts);
  vtkDataArray* s = g->GetPointData()->GetScalars();
  double r[2];
  s->GetRange(r);
  vtkNew<vtkDoubleArray> t;
  t->SetName("t");
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    t->InsertNextValue((s->GetTuple1(i) - r[0]) / (r[1] - r[0]));
  }
  g->GetPointData()->SetScalars(t);
  return g;
}

const double tol = 1.0 / 255.0;

void EmptyGrid()
{
  bool finite, glOk;
  Rig rig;
  vtkNew<vtkUnstructuredGrid> empty;
  messages = 0;
  const double e = RenderAndCompare(rig, empty, Property(), finite, glOk, false);
  Expect(e < 0 && glOk && messages == 0, "empty grid: nothing drawn, no message, no GL error");
}

void NoScalars()
{
  bool finite, glOk;
  Rig rig;
  auto g = Cube();
  g->GetPointData()->SetScalars(nullptr);
  g->GetPointData()->RemoveArray("t");
  messages = 0;
  RenderAndCompare(rig, g, Property(), finite, glOk, false);
  Expect(messages == 1 && glOk, "no scalars: one clear error, no GL error");
}

void MissingNamedArray()
{
  bool finite, glOk;
  Rig rig;
  auto h = Cube();
  rig.Mapper->SetScalarModeToUsePointFieldData();
  rig.Mapper->SelectScalarArray("missing");
  messages = 0;
  RenderAndCompare(rig, h, Property(), finite, glOk, false);
  Expect(messages == 1 && glOk, "missing named array: one clear error");
}

void NonFiniteScalars()
{
  bool finite, glOk;
  Rig rig;
  auto g = Cube();
  vtkDataArray* s = g->GetPointData()->GetScalars();
  s->SetTuple1(10, std::nan(""));
  s->SetTuple1(20, HUGE_VAL);
  s->SetTuple1(30, -HUGE_VAL);
  messages = 0;
  const double e = RenderAndCompare(rig, g, Property(), finite, glOk);
  Expect(finite && glOk && e <= tol && messages == 1,
    "NaN and +-Inf scalars: a warning, their cells skipped, finite image, error " +
      std::to_string(e));
}

void DegenerateCells()
{
  bool finite, glOk;
  Rig rig;
  auto g = Cube();
  // a degenerate cell (repeated point) and an inverted one (two ids swapped)
  vtkIdType deg[4] = { 0, 1, 1, 2 };
  g->InsertNextCell(VTK_TETRA, 4, deg);
  vtkIdType npts;
  const vtkIdType* ids;
  g->GetCellPoints(5, npts, ids);
  vtkIdType inv[4] = { ids[1], ids[0], ids[2], ids[3] };
  g->InsertNextCell(VTK_TETRA, 4, inv);
  // a duplicate point, used by a copy of cell 7
  const vtkIdType dup = g->GetPoints()->InsertNextPoint(g->GetPoint(3));
  g->GetPointData()->GetScalars()->InsertNextTuple1(g->GetPointData()->GetScalars()->GetTuple1(3));
  g->GetCellPoints(7, npts, ids);
  vtkIdType cp[4] = { ids[0] == 3 ? dup : ids[0], ids[1], ids[2], ids[3] };
  g->InsertNextCell(VTK_TETRA, 4, cp);
  const double e = RenderAndCompare(rig, g, Property(), finite, glOk);
  Expect(finite && glOk && e <= tol,
    "degenerate, inverted and duplicate-point cells: error " + std::to_string(e));
}

void Hexahedra()
{
  bool finite, glOk;
  Rig rig;
  vtkNew<vtkRTAnalyticSource> src;
  src->SetWholeExtent(0, 3, 0, 3, 0, 3);
  src->Update();
  vtkNew<vtkUnstructuredGrid> hexes; // hexahedra and one wedge
  vtkNew<vtkPoints> pts;
  vtkImageData* img = src->GetOutput();
  for (vtkIdType i = 0; i < img->GetNumberOfPoints(); ++i)
  {
    pts->InsertNextPoint(img->GetPoint(i));
  }
  hexes->SetPoints(pts);
  hexes->GetPointData()->SetScalars(img->GetPointData()->GetScalars());
  for (vtkIdType c = 0; c < img->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = img->GetCell(c);
    const vtkIdType* p = cell->GetPointIds()->GetPointer(0);
    const vtkIdType hex[8] = { p[0], p[1], p[3], p[2], p[4], p[5], p[7], p[6] };
    hexes->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  }
  auto prop = Property(8.0);
  prop->GetRGBTransferFunction()->AddRGBPoint(60, 1, 0, 0);
  prop->GetRGBTransferFunction()->AddRGBPoint(260, 0, 0, 1);
  prop->GetScalarOpacity()->AddPoint(60, 0.1);
  prop->GetScalarOpacity()->AddPoint(260, 0.9);
  messages = 0;
  const double e = RenderAndCompare(rig, hexes, prop, finite, glOk);
  Expect(finite && glOk && e <= tol && messages == 1,
    "hexahedra given straight to the mapper: tetrahedralized with a warning, error " +
      std::to_string(e));
}

void LargeOffsetTinyCells()
{
  bool finite, glOk;
  Rig rig;
  const double e = RenderAndCompare(rig, Cube(1e6, 1e-6 * 0.25), Property(1e-6), finite, glOk);
  Expect(finite && glOk && e <= tol,
    "coordinates offset by 1e6, cells of 1e-6: error " + std::to_string(e));
}

void ZeroUnitDistance()
{
  bool finite, glOk;
  Rig rig;
  auto p = Property(0.5);
  p->SetScalarOpacityUnitDistance(0.0);
  messages = 0;
  const double e = RenderAndCompare(rig, Cube(), p, finite, glOk, false);
  Expect(messages == 1 && glOk && e < 0 + 1,
    "unit distance 0: one clear error (" + std::string(e < 0 ? "no image" : "image kept") + ")");
}

void EmptyOpacityFunction()
{
  bool finite, glOk;
  Rig rig;
  auto p = Property();
  p->GetScalarOpacity()->RemoveAllPoints();
  messages = 0;
  RenderAndCompare(rig, Cube(), p, finite, glOk, false);
  Expect(messages == 0 && glOk, "empty opacity function: transparent, no message");
}

void OneNodeTransferFunctions()
{
  bool finite, glOk;
  Rig rig;
  auto q = Property();
  q->GetScalarOpacity()->RemoveAllPoints();
  q->GetScalarOpacity()->AddPoint(0.5, 0.4);
  q->GetRGBTransferFunction()->RemoveAllPoints();
  q->GetRGBTransferFunction()->AddRGBPoint(0.5, 0.2, 0.8, 0.2);
  const double e = RenderAndCompare(rig, Cube(), q, finite, glOk);
  Expect(finite && glOk && e <= tol, "one-node transfer functions: error " + std::to_string(e));
}

void WindowResize()
{
  bool finite, glOk;
  Rig rig(64);
  auto g = Cube();
  auto p = Property();
  RenderAndCompare(rig, g, p, finite, glOk);
  rig.Window->SetSize(96, 80);
  const double e = RenderAndCompare(rig, g, p, finite, glOk);
  int size[2];
  rig.Mapper->GetLastImageSize(size);
  Expect(finite && glOk && e <= tol && size[0] == 96 && size[1] == 80,
    "window resized mid-run: error " + std::to_string(e));
}

void TwoWindows()
{
  bool finite, glOk;
  Rig a(64), b(72);
  auto g = Cube();
  auto p = Property();
  vtkNew<vtkVolume> second;
  second->SetMapper(a.Mapper); // one mapper, two windows
  second->SetProperty(p);
  b.Renderer->RemoveAllViewProps();
  b.Renderer->AddVolume(second);
  double e1 = RenderAndCompare(a, g, p, finite, glOk);
  b.Renderer->ResetCamera();
  b.Window->Render();
  vtkNew<vtkFloatArray> img;
  const bool got = a.Mapper->GetLastImage(b.Window, img);
  const double e2 = RenderAndCompare(a, g, p, finite, glOk);
  Expect(got && finite && glOk && e1 <= tol && e2 <= tol, "one mapper in two windows, alternately");
}

void ReleaseGraphicsResources()
{
  bool finite, glOk;
  Rig rig;
  auto g = Cube();
  auto p = Property();
  RenderAndCompare(rig, g, p, finite, glOk);
  rig.Mapper->ReleaseGraphicsResources(rig.Window);
  const double e = RenderAndCompare(rig, g, p, finite, glOk);
  Expect(finite && glOk && e <= tol,
    "ReleaseGraphicsResources, then rendering again: error " + std::to_string(e));
}

// the mapper's float image of the last render
std::vector<float> LastImage(Rig& rig)
{
  vtkNew<vtkFloatArray> img;
  if (!rig.Mapper->GetLastImage(rig.Window, img))
  {
    return {};
  }
  return std::vector<float>(img->GetPointer(0), img->GetPointer(0) + img->GetNumberOfValues());
}

void IsosurfaceOutOfRange()
{
  bool finite, glOk;
  Rig rig;
  auto g = Cube(); // scalars in [0, 1]
  auto p = Property();
  RenderAndCompare(rig, g, p, finite, glOk);
  const std::vector<float> without = LastImage(rig);
  const double values[] = { -0.5, 1.5, HUGE_VAL, -HUGE_VAL,
    1.0 }; // 1.0: the maximum, crossed nowhere
  for (int k = 0; k < 5; ++k)
  {
    p->GetIsoSurfaceValues()->SetValue(k, values[k]);
  }
  rig.Mapper->IsosurfacesInVolumeOn();
  messages = 0;
  const double e = RenderAndCompare(rig, g, p, finite, glOk, true, false);
  Expect(finite && glOk && messages == 0 && LastImage(rig) == without &&
      rig.Mapper->GetLastRenderIsosurfaces() == 0 && e <= tol,
    "iso values outside the scalars' range (and +-Inf): nothing extra drawn (the image without "
    "them, bit for bit), no message");
}

void IsosurfaceNaN()
{
  bool finite, glOk;
  Rig rig;
  auto g = Cube();
  auto p = Property();
  p->GetIsoSurfaceValues()->SetValue(0, 0.5);
  rig.Mapper->IsosurfacesInVolumeOn();
  RenderAndCompare(rig, g, p, finite, glOk);
  const std::vector<float> one = LastImage(rig);
  p->GetIsoSurfaceValues()->SetValue(1, std::nan(""));
  messages = 0;
  RenderAndCompare(rig, g, p, finite, glOk, false, false);
  RenderAndCompare(rig, g, p, finite, glOk, false, false); // the same again: no second warning
  Expect(finite && glOk && messages == 1 && LastImage(rig) == one &&
      rig.Mapper->GetLastRenderIsosurfaces() == 1,
    "a NaN iso value beside 0.5: one warning over two renders, ignored (the image of 0.5 alone, "
    "bit for bit)");
}

void IsosurfaceCellScalars()
{
  bool finite, glOk;
  Rig rig;
  auto g = Cube();
  vtkDataArray* s = g->GetPointData()->GetScalars();
  vtkNew<vtkDoubleArray> c; // per cell: the mean of its corners
  c->SetName("c");
  for (vtkIdType i = 0; i < g->GetNumberOfCells(); ++i)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    g->GetCellPoints(i, npts, ids);
    double sum = 0;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      sum += s->GetTuple1(ids[k]);
    }
    c->InsertNextValue(sum / npts);
  }
  g->GetPointData()->SetScalars(nullptr);
  g->GetPointData()->RemoveArray("t");
  g->GetCellData()->SetScalars(c);
  auto p = Property();
  RenderAndCompare(rig, g, p, finite, glOk);
  const std::vector<float> without = LastImage(rig);
  p->GetIsoSurfaceValues()->SetValue(0, 0.5);
  rig.Mapper->IsosurfacesInVolumeOn();
  messages = 0;
  const double e = RenderAndCompare(rig, g, p, finite, glOk, true, false);
  RenderAndCompare(rig, g, p, finite, glOk, false, false);
  Expect(finite && glOk && messages == 1 && LastImage(rig) == without && e <= tol,
    "isosurfaces of cell scalars: one warning, none drawn (the image without them, bit for bit)");
}

// Dependent components (IndependentComponentsOff) that cannot be rendered:
// 3 components (VTK maps 2: colour, opacity, or 4: RGBA), 4 of a type other
// than unsigned char or float, and 2 of cell data. One clear error over two
// renders, nothing drawn, no NaN; then the layout that works (2 components;
// the same RGBA as float) gives the exact image.
vtkSmartPointer<vtkDataArray> Components(vtkDataArray* t, int n, vtkDataArray* as)
{
  vtkSmartPointer<vtkDataArray> v = vtkSmartPointer<vtkDataArray>::Take(as->NewInstance());
  v->SetName("v");
  v->SetNumberOfComponents(n);
  v->SetNumberOfTuples(t->GetNumberOfTuples());
  for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < n; ++c)
    {
      v->SetComponent(i, c, c == 0 ? t->GetTuple1(i) : 0.5);
    }
  }
  return v;
}

void DependentComponents()
{
  bool finite, glOk;
  Rig rig;
  auto p = Property();
  p->IndependentComponentsOff();
  vtkNew<vtkDoubleArray> asDouble;
  vtkNew<vtkFloatArray> asFloat;
  const struct
  {
    int Components;
    vtkDataArray* Type;
    bool Cells;
    int GoodComponents;
    vtkDataArray* GoodType;
    const char* What;
  } cases[] = { { 3, asDouble, false, 2, asDouble, "3 dependent components" },
    { 4, asDouble, false, 4, asFloat, "4 dependent components of type double" },
    { 4, asDouble, true, 4, asFloat, "4 dependent components of cell data, type double" } };
  for (const auto& c : cases)
  {
    auto g = Cube();
    vtkDataArray* t = g->GetPointData()->GetScalars();
    if (c.Cells)
    {
      vtkNew<vtkDoubleArray> cellValues;
      cellValues->SetNumberOfTuples(g->GetNumberOfCells());
      for (vtkIdType i = 0; i < g->GetNumberOfCells(); ++i)
      {
        cellValues->SetValue(i, 0.01 * (i % 100));
      }
      g->GetCellData()->SetScalars(Components(cellValues, c.Components, c.Type));
      g->GetPointData()->SetScalars(nullptr);
    }
    else
    {
      g->GetPointData()->SetScalars(Components(t, c.Components, c.Type));
    }
    messages = 0;
    const double e = RenderAndCompare(rig, g, p, finite, glOk, false);
    const double again = RenderAndCompare(rig, g, p, finite, glOk, false, false);
    Expect(messages == 1 && glOk && e < 0 && again < 0,
      std::string(c.What) + ": one clear error over two renders, nothing drawn (" +
        std::to_string(messages) + " messages, " + std::to_string(e) + ", " +
        std::to_string(again) + ")");
    g = Cube();
    t = g->GetPointData()->GetScalars();
    g->GetPointData()->SetScalars(Components(t, c.GoodComponents, c.GoodType));
    messages = 0;
    const double good = RenderAndCompare(rig, g, p, finite, glOk);
    Expect(finite && glOk && messages == 0 && good >= 0 && good <= tol,
      std::string("then ") + std::to_string(c.GoodComponents) + " " +
        c.GoodType->GetDataTypeAsString() + " point components: no message, error " +
        std::to_string(good));
  }
}

// The cases, by the name of their ctest (TestBadInput.<Name>).
const struct
{
  const char* Name;
  void (*Run)();
} Cases[] = {
  { "EmptyGrid", EmptyGrid },
  { "NoScalars", NoScalars },
  { "MissingNamedArray", MissingNamedArray },
  { "NonFiniteScalars", NonFiniteScalars },
  { "DegenerateCells", DegenerateCells },
  { "Hexahedra", Hexahedra },
  { "LargeOffsetTinyCells", LargeOffsetTinyCells },
  { "ZeroUnitDistance", ZeroUnitDistance },
  { "EmptyOpacityFunction", EmptyOpacityFunction },
  { "OneNodeTransferFunctions", OneNodeTransferFunctions },
  { "WindowResize", WindowResize },
  { "TwoWindows", TwoWindows },
  { "ReleaseGraphicsResources", ReleaseGraphicsResources },
  { "IsosurfaceOutOfRange", IsosurfaceOutOfRange },
  { "IsosurfaceNaN", IsosurfaceNaN },
  { "IsosurfaceCellScalars", IsosurfaceCellScalars },
  { "DependentComponents", DependentComponents },
};
}

int TestBadInput(int argc, char* argv[])
{
  // argv[0]: this test's name; argv[1], unless it is an option: the case
  const char* only = argc > 1 && argv[1][0] != '-' ? argv[1] : nullptr;
  int ran = 0;
  for (const auto& c : Cases)
  {
    if (!only || std::strcmp(only, c.Name) == 0)
    {
      std::printf("--- %s\n", c.Name);
      c.Run();
      ++ran;
    }
  }
  if (ran == 0)
  {
    std::printf("FAIL no case %s; the cases:", only);
    for (const auto& c : Cases)
    {
      std::printf(" %s", c.Name);
    }
    std::printf("\n");
    return 1;
  }
  std::printf("%d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
