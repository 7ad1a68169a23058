#include "ppiRenderLog.h"

#include "vtkLogger.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace ppirender
{
vtkStandardNewMacro(OutputWindow);

void OutputWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Errors: " << this->Errors.size() << "\n";
  os << indent << "Warnings: " << this->Warnings.size() << "\n";
}

void OutputWindow::DisplayText(const char* text)
{
  const std::string line = CondenseVTKMessage(text ? text : "");
  if (line.empty())
  {
    return;
  }
  // The executive's echo of a failed request (a vtkInformation dump) adds
  // nothing to the algorithm's own message.
  if (line.find("returned failure for request") != std::string::npos)
  {
    return;
  }
  std::vector<std::string>& list =
    this->GetCurrentMessageType() == MESSAGE_TYPE_ERROR ? this->Errors : this->Warnings;
  if (std::find(list.begin(), list.end(), line) != list.end())
  {
    return; // repeated
  }
  switch (this->GetCurrentMessageType())
  {
    case MESSAGE_TYPE_ERROR:
      this->Errors.push_back(line);
      break;
    case MESSAGE_TYPE_WARNING:
    case MESSAGE_TYPE_GENERIC_WARNING:
      this->Warnings.push_back(line);
      break;
    default:
      break; // debug and plain text: not ppi-render's output
  }
}

std::string OutputWindow::TakeErrors()
{
  std::string all;
  for (const std::string& e : this->Errors)
  {
    all += (all.empty() ? "" : "; ") + e;
  }
  this->Errors.clear();
  return all;
}

std::vector<std::string> OutputWindow::TakeWarnings()
{
  std::vector<std::string> w;
  w.swap(this->Warnings);
  return w;
}

OutputWindow* OutputWindow::Install()
{
  static OutputWindow* window = nullptr;
  if (!window)
  {
    window = OutputWindow::New();
    vtkOutputWindow::SetInstance(window);
    window->Delete(); // vtkOutputWindow keeps the reference
    // vtkErrorMacro also logs through vtkLogger to stderr; the window has it.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  return window;
}

std::string CondenseVTKMessage(const std::string& text)
{
  static const std::regex location(R"(^(ERROR|Warning|Generic Warning): In .*, line \d+$)");
  static const std::regex sender(R"(^(vtk\w+|\w+) \(0x[0-9a-fA-F]+\): )");
  std::istringstream lines(text);
  std::string line, out;
  while (std::getline(lines, line))
  {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
    {
      line.pop_back();
    }
    if (line.empty() || std::regex_match(line, location))
    {
      continue;
    }
    line = std::regex_replace(line, sender, "$1: ");
    out += (out.empty() ? "" : "; ") + line;
  }
  return out;
}
}
