// libppiRenderExodus: ppi-render's Exodus II reader (VTK::IOExodus, which
// brings NetCDF and HDF5), loaded only for Exodus input. See ppiRenderInput.h.
#include "ppiRenderInput.h"

#include "vtkExodusIIReader.h"
#include "vtkNew.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace
{
std::string Trim(const std::string& s)
{
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
  {
    return "";
  }
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// Sends stderr (fd 2) to a temporary file while it lives: the Exodus and
// NetCDF C libraries print their errors there, several lines each.
class StderrCapture
{
public:
  StderrCapture()
  {
    std::fflush(stderr);
    this->File = std::tmpfile();
    this->Saved = this->File ? dup(2) : -1;
    if (this->Saved >= 0)
    {
      dup2(fileno(this->File), 2);
    }
  }
  ~StderrCapture() { this->Restore(); }
  // The captured lines that say ERROR or NetCDF (else the first line), joined.
  std::string Restore()
  {
    if (this->Saved < 0)
    {
      return "";
    }
    std::fflush(stderr);
    dup2(this->Saved, 2);
    close(this->Saved);
    this->Saved = -1;
    std::rewind(this->File);
    std::string first, errors;
    char buffer[512];
    while (std::fgets(buffer, sizeof(buffer), this->File))
    {
      const std::string line = Trim(buffer);
      if (line.empty())
      {
        continue;
      }
      first = first.empty() ? line : first;
      if (line.find("ERROR") != std::string::npos || line.find("NetCDF:") != std::string::npos)
      {
        errors += (errors.empty() ? "" : "; ") + line;
      }
    }
    std::fclose(this->File);
    this->File = nullptr;
    return errors.empty() ? first : errors;
  }

private:
  StderrCapture(const StderrCapture&) = delete;
  void operator=(const StderrCapture&) = delete;
  std::FILE* File = nullptr;
  int Saved = -1;
};
}

extern "C" __attribute__((visibility("default"))) vtkDataObject* ppiRenderReadExodus(
  const ppirender::InputOptions& o, std::string& error)
{
  StderrCapture capture;
  vtkNew<vtkExodusIIReader> reader;
  if (!reader->CanReadFile(o.File.c_str()))
  {
    const std::string why = capture.Restore();
    error = "not an Exodus II file: " + o.File + (why.empty() ? "" : " (" + why + ")");
    return nullptr;
  }
  reader->SetFileName(o.File.c_str());
  reader->UpdateInformation();
  reader->SetAllArrayStatus(vtkExodusIIReader::NODAL, 1);
  reader->SetAllArrayStatus(vtkExodusIIReader::ELEM_BLOCK, 1);
  const int steps = reader->GetNumberOfTimeSteps();
  if (o.TimeStep < 0 || (steps > 0 && o.TimeStep >= steps))
  {
    error = "--time-step " + std::to_string(o.TimeStep) + " out of range (the file has " +
      std::to_string(steps) + " time steps)";
    return nullptr;
  }
  reader->SetTimeStep(o.TimeStep);
  reader->Update();
  const std::string library = capture.Restore();
  vtkDataObject* output = reader->GetOutputDataObject(0);
  error = "cannot read Exodus II " + o.File + (library.empty() ? "" : ": " + library);
  if (!output)
  {
    return nullptr;
  }
  output->Register(nullptr);
  return output;
}
