#include "ppiRenderInput.h"

#include "ppiRenderLog.h"

#include "vtkAVSucdReader.h"
#include "vtkAppendFilter.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <vtksys/SystemTools.hxx>

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace ppirender
{
namespace
{
std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Trim(const std::string& s)
{
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
  {
    return "";
  }
  const size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> Fields(const std::string& line)
{
  std::istringstream in(line);
  std::vector<std::string> f;
  std::string w;
  while (in >> w)
  {
    f.push_back(w);
  }
  return f;
}

bool IsNumber(const std::string& s)
{
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

bool IsInteger(const std::string& s, long& value)
{
  char* end = nullptr;
  value = std::strtol(s.c_str(), &end, 10);
  return !s.empty() && end && *end == '\0';
}

// The VTK errors reported since the last call, or fallback when there were none.
std::string VTKError(const std::string& fallback)
{
  const std::string e = OutputWindow::Install()->TakeErrors();
  return e.empty() ? fallback : e;
}

// A temporary file name (removed by the caller).
std::string TemporaryFile(const std::string& suffix)
{
  std::string dir = "/tmp";
  if (const char* t = std::getenv("TMPDIR"))
  {
    dir = t;
  }
  std::string name = dir + "/ppi-render-XXXXXX" + suffix;
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  const int fd = mkstemps(buffer.data(), static_cast<int>(suffix.size()));
  if (fd < 0)
  {
    return "";
  }
  close(fd);
  return buffer.data();
}

vtkSmartPointer<vtkDataObject> ReadAVS(const std::string& file, std::string& error)
{
  const std::string copy = TemporaryFile(".inp");
  if (copy.empty())
  {
    error = "cannot create a temporary file for the AVS UCD copy";
    return nullptr;
  }
  if (!SanitizeAVSUCD(file, copy, error))
  {
    std::remove(copy.c_str());
    return nullptr;
  }
  vtkNew<vtkAVSucdReader> reader;
  reader->SetFileName(copy.c_str());
  reader->Update();
  std::remove(copy.c_str());
  vtkSmartPointer<vtkDataObject> output = reader->GetOutputDataObject(0);
  if (reader->GetErrorCode() || !output)
  {
    error = VTKError("vtkAVSucdReader failed");
    return nullptr;
  }
  return output;
}

// PLOT3D and Exodus II readers pull in MPI, NetCDF and HDF5: they live in
// their own modules (libppiRenderPLOT3D.so, libppiRenderExodus.so), loaded
// from ppi-render's ../lib (or the library path) only when a file needs them.
vtkSmartPointer<vtkDataObject> ReadWithModule(
  const char* module, const char* function, const InputOptions& o, std::string& error)
{
  std::vector<std::string> candidates;
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0)
  {
    exe[n] = '\0';
    const std::string bin = vtksys::SystemTools::GetFilenamePath(exe);
    candidates.push_back(bin + "/../lib/" + module);
  }
  candidates.emplace_back(module);
  void* handle = nullptr;
  std::string why;
  for (const std::string& c : candidates)
  {
    if ((handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)))
    {
      break;
    }
    const char* e = dlerror();
    why = e ? e : "";
  }
  if (!handle)
  {
    error = std::string("this format needs ") + module + ", which cannot be loaded (" + why + ")";
    return nullptr;
  }
  auto read = reinterpret_cast<ReaderFunction>(dlsym(handle, function));
  if (!read)
  {
    error = std::string(module) + " has no " + function;
    return nullptr;
  }
  vtkSmartPointer<vtkDataObject> data;
  data.TakeReference(read(o, error));
  const std::string vtkError = OutputWindow::Install()->TakeErrors();
  if (!data || !vtkError.empty())
  {
    error += vtkError.empty() ? "" : ": " + vtkError;
    return nullptr;
  }
  return data; // the module stays loaded: the data's classes live in it
}

template <typename Reader>
vtkSmartPointer<vtkDataObject> ReadWith(
  const std::string& file, const char* what, std::string& error)
{
  vtkNew<Reader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkSmartPointer<vtkDataObject> output = reader->GetOutputDataObject(0);
  const std::string vtkError = OutputWindow::Install()->TakeErrors();
  if (!vtkError.empty() || reader->GetErrorCode() || !output)
  {
    error =
      std::string("cannot read ") + what + " " + file + (vtkError.empty() ? "" : ": " + vtkError);
    return nullptr;
  }
  return output;
}

// A scalar array as one component: the chosen component, or the magnitude.
vtkSmartPointer<vtkDataArray> OneComponent(
  vtkDataArray* array, const std::string& component, std::string& name, std::string& error)
{
  const int n = array->GetNumberOfComponents();
  if (n == 1 && (component.empty() || component == "0"))
  {
    name = array->GetName() ? array->GetName() : "";
    return array;
  }
  long index = -1;
  const bool magnitude = component.empty() || component == "magnitude";
  if (!magnitude && (!IsInteger(component, index) || index < 0 || index >= n))
  {
    error = "--component " + component + ": '" + std::string(array->GetName()) + "' has " +
      std::to_string(n) + " components (use 0.." + std::to_string(n - 1) + " or magnitude)";
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkFloatArray>::New();
  name = std::string(array->GetName()) + (magnitude ? "_magnitude" : "_" + component);
  out->SetName(name.c_str());
  out->SetNumberOfTuples(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    double v = 0;
    if (magnitude)
    {
      for (int c = 0; c < n; ++c)
      {
        const double x = array->GetComponent(i, c);
        v += x * x;
      }
      v = std::sqrt(v);
    }
    else
    {
      v = array->GetComponent(i, static_cast<int>(index));
    }
    out->SetValue(i, static_cast<float>(v));
  }
  return out;
}

std::string ArrayList(vtkDataSet* data)
{
  std::string list;
  for (int pass = 0; pass < 2; ++pass)
  {
    vtkFieldData* fd = pass == 0 ? static_cast<vtkFieldData*>(data->GetPointData())
                                 : static_cast<vtkFieldData*>(data->GetCellData());
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* a = fd->GetArray(i);
      if (!a || !a->GetName())
      {
        continue;
      }
      list += (list.empty() ? "" : ", ") + std::string(a->GetName()) + " (" +
        (pass == 0 ? "point" : "cell") +
        (a->GetNumberOfComponents() > 1
            ? ", " + std::to_string(a->GetNumberOfComponents()) + " components"
            : "") +
        ")";
    }
  }
  return list.empty() ? "none" : list;
}
}

//------------------------------------------------------------------------------
bool SanitizeAVSUCD(const std::string& in, const std::string& out, std::string& error)
{
  std::ifstream file(in, std::ios::binary);
  if (!file)
  {
    error = "cannot open " + in;
    return false;
  }
  if (file.peek() == 7) // binary AVS UCD: vtkAVSucdReader's own format check
  {
    std::ofstream copy(out, std::ios::binary);
    copy << file.rdbuf();
    return static_cast<bool>(copy);
  }
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(file, line))
  {
    lines.push_back(line);
  }
  size_t at = 0;
  auto bad = [&](const std::string& why)
  {
    error = "not a valid ASCII AVS UCD file: " + in + " (line " + std::to_string(at + 1) + ": " +
      why + ")";
    return false;
  };
  std::vector<std::string> result;
  while (at < lines.size() && (Trim(lines[at]).empty() || Trim(lines[at])[0] == '#'))
  {
    result.push_back(lines[at++]);
  }
  if (at >= lines.size())
  {
    return bad("no header");
  }
  const std::vector<std::string> header = Fields(lines[at]);
  long counts[5] = { 0, 0, 0, 0, 0 };
  if (header.size() != 5 ||
    !std::all_of(header.begin(), header.end(), [](const std::string& s) { return IsNumber(s); }))
  {
    return bad("header must be: nodes cells node-fields cell-fields model-fields");
  }
  for (int i = 0; i < 5; ++i)
  {
    if (!IsInteger(header[i], counts[i]) || counts[i] < 0)
    {
      return bad("negative or non-integer count in the header");
    }
  }
  if (counts[0] == 0 || counts[1] == 0)
  {
    return bad("no nodes or no cells");
  }
  result.push_back(Trim(lines[at++]));
  std::set<long> nodeIds;
  for (long n = 0; n < counts[0]; ++n, ++at)
  {
    if (at >= lines.size())
    {
      return bad("file ends inside the node list");
    }
    const auto f = Fields(lines[at]);
    long id = 0;
    if (f.size() != 4 || !IsInteger(f[0], id) || !IsNumber(f[1]) || !IsNumber(f[2]) ||
      !IsNumber(f[3]))
    {
      return bad("node lines must be: id x y z");
    }
    nodeIds.insert(id);
    result.push_back(Trim(lines[at]));
  }
  const std::map<std::string, size_t> cellSizes = { { "pt", 1 }, { "line", 2 }, { "tri", 3 },
    { "quad", 4 }, { "tet", 4 }, { "pyr", 5 }, { "prism", 6 }, { "hex", 8 } };
  std::set<long> cellIds;
  for (long c = 0; c < counts[1]; ++c, ++at)
  {
    if (at >= lines.size())
    {
      return bad("file ends inside the cell list");
    }
    const auto f = Fields(lines[at]);
    long id = 0, material = 0;
    if (f.size() < 3 || !IsInteger(f[0], id) || !IsInteger(f[1], material))
    {
      return bad("cell lines must be: id material type node...");
    }
    auto size = cellSizes.find(f[2]);
    if (size == cellSizes.end())
    {
      return bad("unknown cell type '" + f[2] + "'");
    }
    if (f.size() != 3 + size->second)
    {
      return bad("a " + f[2] + " needs " + std::to_string(size->second) + " nodes");
    }
    for (size_t k = 3; k < f.size(); ++k)
    {
      long node = 0;
      if (!IsInteger(f[k], node) || !nodeIds.count(node))
      {
        return bad("cell refers to node '" + f[k] + "', which is not defined");
      }
    }
    cellIds.insert(id);
    result.push_back(Trim(lines[at]));
  }
  // Node data, then cell data: "n veclen...", n "label, units" lines, values.
  for (int section = 0; section < 2; ++section)
  {
    if (counts[2 + section] == 0)
    {
      continue;
    }
    if (at >= lines.size())
    {
      return bad("file ends before the data section");
    }
    const auto f = Fields(lines[at]);
    long components = 0, total = 0;
    if (f.empty() || !IsInteger(f[0], components) || components < 1 ||
      f.size() != static_cast<size_t>(components) + 1)
    {
      return bad("data section must start with: count veclen...");
    }
    for (size_t k = 1; k < f.size(); ++k)
    {
      long v = 0;
      if (!IsInteger(f[k], v) || v < 1)
      {
        return bad("bad vector length '" + f[k] + "'");
      }
      total += v;
    }
    result.push_back(Trim(lines[at++]));
    for (long k = 0; k < components; ++k, ++at)
    {
      if (at >= lines.size())
      {
        return bad("file ends inside the data labels");
      }
      std::string label = Trim(lines[at]);
      const size_t comma = label.find(',');
      std::string name = Trim(comma == std::string::npos ? label : label.substr(0, comma));
      std::string units = comma == std::string::npos ? "" : Trim(label.substr(comma + 1));
      if (name.empty())
      {
        return bad("empty data label");
      }
      result.push_back(name + ", " + (units.empty() ? "none" : units));
    }
    const long rows = section == 0 ? counts[0] : counts[1];
    const std::set<long>& ids = section == 0 ? nodeIds : cellIds;
    for (long r = 0; r < rows; ++r, ++at)
    {
      if (at >= lines.size())
      {
        return bad("file ends inside the data values");
      }
      const auto v = Fields(lines[at]);
      long id = 0;
      if (v.size() != static_cast<size_t>(total) + 1 || !IsInteger(v[0], id) || !ids.count(id) ||
        !std::all_of(v.begin() + 1, v.end(), [](const std::string& s) { return IsNumber(s); }))
      {
        return bad("data lines must be: id and " + std::to_string(total) + " numbers");
      }
      result.push_back(Trim(lines[at]));
    }
  }
  std::ofstream copy(out);
  for (const std::string& l : result)
  {
    copy << l << "\n";
  }
  if (!copy)
  {
    error = "cannot write the AVS UCD copy " + out;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool ReadInput(const InputOptions& o, Input& input, std::string& error)
{
  OutputWindow::Install()->TakeErrors();
  for (const std::string& f : { o.File, o.SecondFile })
  {
    if (f.empty())
    {
      continue;
    }
    if (!vtksys::SystemTools::FileExists(f, true))
    {
      error = "no such file: " + f;
      return false;
    }
    if (access(f.c_str(), R_OK) != 0)
    {
      error = "cannot read " + f + " (permission denied)";
      return false;
    }
  }
  const std::string ext = Lower(vtksys::SystemTools::GetFilenameLastExtension(o.File));
  vtkSmartPointer<vtkDataObject> data;
  if (!o.SecondFile.empty())
  {
    input.Format = "PLOT3D";
    data = ReadWithModule("libppiRenderPLOT3D.so", "ppiRenderReadPLOT3D", o, error);
  }
  else if (ext == ".inp")
  {
    input.Format = "AVS UCD";
    data = ReadAVS(o.File, error);
  }
  else if (ext == ".ex2" || ext == ".exo" || ext == ".e" || ext == ".exii" || ext == ".g")
  {
    input.Format = "Exodus II";
    data = ReadWithModule("libppiRenderExodus.so", "ppiRenderReadExodus", o, error);
  }
  else if (ext == ".vtk")
  {
    input.Format = "legacy VTK";
    data = ReadWith<vtkDataSetReader>(o.File, "legacy VTK", error);
  }
  else if (ext.size() == 4 && ext.compare(0, 3, ".vt") == 0)
  {
    input.Format = "VTK XML";
    data = ReadWith<vtkXMLGenericDataObjectReader>(o.File, "VTK XML", error);
  }
  else if (ext == ".xyz" || ext == ".x" || ext == ".p3d" || ext == ".q" || ext == ".bin")
  {
    error = "PLOT3D needs two files: the xyz (grid) file and the q (solution) file";
    return false;
  }
  else
  {
    error = "unknown file type '" + ext +
      "' (known: .vtu .vtk .vt? (XML), .ex2 .exo .e (Exodus II), .inp (AVS UCD), "
      "PLOT3D xyz + q pair)";
    return false;
  }
  if (!data)
  {
    return false;
  }

  // Composite (Exodus, PLOT3D, .vtm): the leaves appended into one grid.
  vtkSmartPointer<vtkDataSet> dataset = vtkDataSet::SafeDownCast(data);
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    // One leaf (PLOT3D's single grid) is used as it is: a structured grid
    // splits into 5 tetrahedra per hexahedron, an unstructured one into 6.
    std::vector<vtkDataSet*> leaves;
    auto it = vtkSmartPointer<vtkCompositeDataIterator>::Take(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
      if (leaf && leaf->GetNumberOfCells() > 0)
      {
        leaves.push_back(leaf);
      }
    }
    if (leaves.size() == 1)
    {
      dataset = leaves[0];
    }
    else if (leaves.size() > 1)
    {
      vtkNew<vtkAppendFilter> append;
      for (vtkDataSet* leaf : leaves)
      {
        append->AddInputData(leaf);
      }
      append->Update();
      dataset = append->GetOutput();
    }
  }
  if (!dataset || dataset->GetNumberOfPoints() == 0 || dataset->GetNumberOfCells() == 0)
  {
    error = o.File + ": no cells to render (" +
      (dataset ? "the data set is empty" : std::string("not a data set: ") + data->GetClassName()) +
      ")";
    return false;
  }
  input.InputCells = dataset->GetNumberOfCells();

  // Scalars: the named array or the active scalars, point data first.
  vtkDataArray* array = nullptr;
  bool cell = false;
  if (!o.Association.empty() && o.Association != "point" && o.Association != "cell")
  {
    error = "--association must be point or cell, not '" + o.Association + "'";
    return false;
  }
  const bool allowPoint = o.Association != "cell", allowCell = o.Association != "point";
  if (!o.Array.empty())
  {
    if (allowPoint && (array = dataset->GetPointData()->GetArray(o.Array.c_str())))
    {
      cell = false;
    }
    else if (allowCell && (array = dataset->GetCellData()->GetArray(o.Array.c_str())))
    {
      cell = true;
    }
    if (!array)
    {
      error = "no " + (o.Association.empty() ? std::string("point or cell") : o.Association) +
        " array '" + o.Array + "' in " + o.File + " (arrays: " + ArrayList(dataset) + ")";
      return false;
    }
  }
  else
  {
    if (allowPoint)
    {
      array = dataset->GetPointData()->GetScalars();
      if (!array && dataset->GetPointData()->GetNumberOfArrays() > 0)
      {
        array = dataset->GetPointData()->GetArray(0);
      }
    }
    if (!array && allowCell)
    {
      cell = true;
      array = dataset->GetCellData()->GetScalars();
      if (!array && dataset->GetCellData()->GetNumberOfArrays() > 0)
      {
        array = dataset->GetCellData()->GetArray(0);
      }
    }
    if (!array)
    {
      error = o.File + " has no " +
        (o.Association.empty() ? std::string("point or cell") : o.Association) +
        " data array to render";
      return false;
    }
  }
  if (!array->GetName())
  {
    array->SetName("scalars");
  }
  std::string name;
  vtkSmartPointer<vtkDataArray> scalars = OneComponent(array, o.Component, name, error);
  if (!scalars)
  {
    return false;
  }

  // Tetrahedra only: tetrahedralize anything else.
  vtkSmartPointer<vtkUnstructuredGrid> grid = vtkUnstructuredGrid::SafeDownCast(dataset);
  const bool allTets = grid && grid->IsHomogeneous() && grid->GetCellType(0) == VTK_TETRA;
  auto copy = vtkSmartPointer<vtkDataSet>::Take(dataset->NewInstance());
  copy->ShallowCopy(dataset);
  (cell ? static_cast<vtkDataSetAttributes*>(copy->GetCellData())
        : static_cast<vtkDataSetAttributes*>(copy->GetPointData()))
    ->AddArray(scalars);
  (cell ? static_cast<vtkDataSetAttributes*>(copy->GetCellData())
        : static_cast<vtkDataSetAttributes*>(copy->GetPointData()))
    ->SetActiveScalars(name.c_str());
  if (cell)
  {
    copy->GetPointData()->SetActiveScalars(nullptr);
  }
  if (allTets)
  {
    input.Grid = vtkUnstructuredGrid::SafeDownCast(copy);
  }
  else
  {
    vtkNew<vtkDataSetTriangleFilter> tetra;
    tetra->SetInputData(copy);
    tetra->TetrahedraOnlyOn();
    tetra->Update();
    input.Grid = tetra->GetOutput();
    input.Tetrahedralized = true;
  }
  if (!input.Grid || input.Grid->GetNumberOfCells() == 0)
  {
    error = o.File + ": no 3D cells (tetrahedralizing left nothing to render)";
    return false;
  }
  input.ArrayName = name;
  input.CellData = cell;
  scalars->GetRange(input.Range, 0);
  const std::string late = OutputWindow::Install()->TakeErrors();
  if (!late.empty())
  {
    error = o.File + ": " + late;
    return false;
  }
  return true;
}
}
