#include "vtkPartialPreIntegrationAutoColoring.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkSMArrayListDomain.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxyIterator.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSession.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMStringListDomain.h"

#include <cstring>
#include <set>

namespace
{
const char* const TypeName = vtkPartialPreIntegrationAutoColoring::GetRepresentationType();

bool IsOurs(vtkSMProxy* proxy)
{
  const char* type = vtkSMPropertyHelper(proxy, "Representation", true).GetAsString();
  return type && std::strcmp(type, TypeName) == 0;
}

// Offers our type: a representation proxy of a type our <Extension> blocks extend.
bool OffersOurs(vtkSMProxy* proxy)
{
  vtkSMProperty* type = proxy->GetProperty("Representation");
  auto* domain = type ? type->FindDomain<vtkSMStringListDomain>() : nullptr;
  unsigned int index;
  return domain && domain->IsInDomain(TypeName, index);
}

// Scalar Opacity Unit Distance: the stock volume representation's property and
// ours (our sub-proxy's, exposed under another name), one value.
const char* const StockUnitDistance = "ScalarOpacityUnitDistance";
const char* const OurUnitDistance = "PPIScalarOpacityUnitDistance";

void CopyUnitDistance(vtkSMProxy* proxy, const char* from, const char* to)
{
  if (!proxy->GetProperty(from) || !proxy->GetProperty(to))
  {
    return;
  }
  const double value = vtkSMPropertyHelper(proxy, from).GetAsDouble();
  if (vtkSMPropertyHelper(proxy, to).GetAsDouble() != value)
  {
    vtkSMPropertyHelper(proxy, to).Set(value);
    proxy->UpdateProperty(to);
  }
}

// The proxies and session proxy managers being watched (each entry removed
// when its observer goes, i.e. when the object it observes is deleted).
std::set<vtkSMProxy*> WatchedProxies;
std::set<vtkSMSessionProxyManager*> WatchedSessions;

// On one representation proxy: a change of Representation to ours, seen when
// the property is set, is acted on at the end of the UpdateVTKObjects() that
// pushes it (UpdateEvent), where the proxy's properties are consistent. This is
// where SetRepresentationType (the GUI's Representation toolbar and Properties
// panel, pvpython) and `display.Representation = ...` both arrive. A state
// file's proxies get their properties before they are registered (and
// watched), so they stay as the file has them.
class RepresentationObserver : public vtkCommand
{
public:
  static RepresentationObserver* New() { return new RepresentationObserver; }
  vtkSMProxy* Proxy = nullptr;
  bool Pending = false;

  void Execute(vtkObject* caller, unsigned long event, void* data) override
  {
    vtkSMProxy* proxy = vtkSMProxy::SafeDownCast(caller);
    if (!proxy)
    {
      return;
    }
    if (event == vtkCommand::PropertyModifiedEvent)
    {
      const char* name = static_cast<const char*>(data);
      if (name && std::strcmp(name, "Representation") == 0)
      {
        this->Pending = IsOurs(proxy);
      }
      else if (name && std::strcmp(name, OurUnitDistance) == 0)
      {
        // ParaView shares the stock property with ours one way (stock to
        // ours); an edit in our group goes back to the stock one here
        CopyUnitDistance(proxy, OurUnitDistance, StockUnitDistance);
      }
    }
    else if (event == vtkCommand::UpdateEvent && this->Pending)
    {
      this->Pending = false;
      if (IsOurs(proxy))
      {
        vtkPartialPreIntegrationAutoColoring::ColorByFirstArray(proxy);
      }
    }
  }

protected:
  ~RepresentationObserver() override { WatchedProxies.erase(this->Proxy); }
};

void WatchProxy(vtkSMProxy* proxy)
{
  if (!vtkSMPVRepresentationProxy::SafeDownCast(proxy) || WatchedProxies.count(proxy) ||
    !OffersOurs(proxy))
  {
    return;
  }
  WatchedProxies.insert(proxy);
  vtkNew<RepresentationObserver> observer;
  observer->Proxy = proxy;
  proxy->AddObserver(vtkCommand::PropertyModifiedEvent, observer);
  proxy->AddObserver(vtkCommand::UpdateEvent, observer);
}

// On a session proxy manager: every representation proxy registered in it.
class SessionObserver : public vtkCommand
{
public:
  static SessionObserver* New() { return new SessionObserver; }
  vtkSMSessionProxyManager* Session = nullptr;

  void Execute(vtkObject*, unsigned long, void* data) override
  {
    auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(data);
    if (info && info->Type == vtkSMProxyManager::RegisteredProxyInformation::PROXY && info->Proxy &&
      info->GroupName && std::strcmp(info->GroupName, "representations") == 0)
    {
      WatchProxy(info->Proxy);
    }
  }

protected:
  ~SessionObserver() override { WatchedSessions.erase(this->Session); }
};

void WatchSession(vtkSMSessionProxyManager* pxm)
{
  if (!pxm || WatchedSessions.count(pxm))
  {
    return;
  }
  WatchedSessions.insert(pxm);
  vtkNew<SessionObserver> observer;
  observer->Session = pxm;
  pxm->AddObserver(vtkCommand::RegisterEvent, observer);
  // representations registered before the plugin was loaded
  vtkNew<vtkSMProxyIterator> iter;
  iter->SetSessionProxyManager(pxm);
  iter->SetModeToOneGroup();
  for (iter->Begin("representations"); !iter->IsAtEnd(); iter->Next())
  {
    WatchProxy(iter->GetProxy());
  }
}

// On the proxy manager: each new session (a new connection becomes active).
class ProxyManagerObserver : public vtkCommand
{
public:
  static ProxyManagerObserver* New() { return new ProxyManagerObserver; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (auto* session = static_cast<vtkSMSession*>(data))
    {
      WatchSession(session->GetSessionProxyManager());
    }
  }
};
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationAutoColoring::Install()
{
  static bool installed = false;
  if (installed || !vtkSMProxyManager::IsInitialized())
  {
    return;
  }
  installed = true;
  vtkSMProxyManager* pm = vtkSMProxyManager::GetProxyManager();
  vtkNew<ProxyManagerObserver> observer;
  pm->AddObserver(vtkSMProxyManager::ActiveSessionChanged, observer);
  WatchSession(pm->GetActiveSessionProxyManager());
}

//------------------------------------------------------------------------------
bool vtkPartialPreIntegrationAutoColoring::ColorByFirstArray(vtkSMProxy* proxy)
{
  // The "Volume" branch of vtkSMPVRepresentationProxy::SetRepresentationType
  // (ParaView 5.11), unchanged.
  auto* representation = vtkSMPVRepresentationProxy::SafeDownCast(proxy);
  if (!representation || representation->GetUsingScalarColoring())
  {
    return false;
  }
  vtkSMProperty* colorArrayName = representation->GetProperty("ColorArrayName");
  auto* arrays = colorArrayName ? colorArrayName->FindDomain<vtkSMArrayListDomain>() : nullptr;
  if (!arrays || arrays->GetNumberOfStrings() == 0)
  {
    return false;
  }
  unsigned int index = 0;
  for (unsigned int cc = 0; cc < arrays->GetNumberOfStrings(); ++cc)
  {
    if (arrays->GetFieldAssociation(cc) == vtkDataObject::POINT)
    {
      index = cc;
      break;
    }
  }
  if (!representation->SetScalarColoring(
        arrays->GetString(index), arrays->GetFieldAssociation(index)))
  {
    return false;
  }
  representation->RescaleTransferFunctionToDataRange(true);
  return true;
}
