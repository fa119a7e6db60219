// Keys, slider, picking and script replay of the interactive viewer (see interaction.h).
#include "interaction.h"

#include <vtkCallbackCommand.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include "core/input_error.h"
#include "core/output_files.h"

namespace cm::viewer {
namespace {

const char* kHelp =
    "a/A array  m/M muscle  s/S statistic  [ ] floor  h head  t sites  o spheres  c coil  n/N site\n"
    "-/+ head opacity  ,/. cortex opacity  p or Ctrl+click pick  x hide chart  v/r camera  q quit";

struct Viewer {
  Scene* scene = nullptr;
  PickChart* chart = nullptr;
  vtkSmartPointer<vtkSliderWidget> slider;
  std::vector<std::string> script;
  size_t next_token = 0;
  int exit_code = 0;
};

void sync_slider(Viewer& v) {
  if (!v.slider) return;
  auto* rep = vtkSliderRepresentation2D::SafeDownCast(v.slider->GetRepresentation());
  rep->SetValue(v.scene->state.floor);
}

void toggle(vtkActor* a) {
  if (a) a->SetVisibility(!a->GetVisibility());
}

void pick_at(Viewer& v, int x, int y) {
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  picker->AddPickList(v.scene->cortex);
  if (!picker->Pick(x, y, 0, v.scene->renderer) || picker->GetPointId() < 0) {
    std::cout << "pick: no cortex vertex at display (" << x << ", " << y << ")" << std::endl;
    return;
  }
  std::cout << show_pick(*v.scene, *v.chart, static_cast<int>(picker->GetPointId())) << std::endl;
}

class ViewerStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera);
  Viewer* viewer = nullptr;

  void OnChar() override {
    auto* rwi = this->Interactor;
    const char key = rwi->GetKeyCode();
    const std::string sym = rwi->GetKeySym() ? rwi->GetKeySym() : "";
    if (key == 'q' || key == 27 || sym == "Escape") {
      rwi->TerminateApp();
      return;
    }
    try {
      if (key == 'p') {
        pick_at(*viewer, rwi->GetEventPosition()[0], rwi->GetEventPosition()[1]);
      } else if (!apply_key(*viewer->scene, *viewer->chart, key)) {
        return;
      }
    } catch (const InputError& e) {  // keep the window: report and go on
      std::cerr << "corticomap-view: " << e.what() << std::endl;
    }
    sync_slider(*viewer);
    rwi->Render();
  }
  void OnLeftButtonDown() override {
    if (this->Interactor->GetControlKey()) {
      pick_at(*viewer, this->Interactor->GetEventPosition()[0], this->Interactor->GetEventPosition()[1]);
      this->Interactor->Render();
      return;
    }
    vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
  }
};
vtkStandardNewMacro(ViewerStyle);

void on_slider(vtkObject* caller, unsigned long, void* client, void*) {
  auto* v = static_cast<Viewer*>(client);
  auto* widget = vtkSliderWidget::SafeDownCast(caller);
  const double f = vtkSliderRepresentation2D::SafeDownCast(widget->GetRepresentation())->GetValue();
  v->scene->state.floor_given = true;  // the user's choice survives array switches
  set_floor(*v->scene, f);
}

vtkSmartPointer<vtkSliderWidget> floor_slider(Viewer& v, vtkRenderWindowInteractor* rwi) {
  auto rep = vtkSmartPointer<vtkSliderRepresentation2D>::New();
  rep->SetMinimumValue(0.005);
  rep->SetMaximumValue(1.0);
  rep->SetValue(v.scene->state.floor);
  rep->SetTitleText("colour floor");
  rep->SetLabelFormat("%.3f");
  rep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  rep->GetPoint1Coordinate()->SetValue(0.25, 0.14);
  rep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  rep->GetPoint2Coordinate()->SetValue(0.50, 0.14);
  rep->SetSliderLength(0.02);
  rep->SetTubeWidth(0.006);
  rep->SetTitleHeight(0.018);
  rep->SetLabelHeight(0.016);
  rep->GetTitleProperty()->SetColor(0, 0, 0);
  rep->GetLabelProperty()->SetColor(0, 0, 0);
  rep->GetTubeProperty()->SetColor(0.4, 0.4, 0.4);
  rep->GetSliderProperty()->SetColor(0.1, 0.3, 0.9);
  auto w = vtkSmartPointer<vtkSliderWidget>::New();
  w->SetInteractor(rwi);
  w->SetRepresentation(rep);
  w->SetAnimationModeToAnimate();
  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetCallback(on_slider);
  cb->SetClientData(&v);
  w->AddObserver(vtkCommand::InteractionEvent, cb);
  w->EnabledOn();
  return w;
}

int delay_of(const std::string& token) {
  if (token.rfind("wait:", 0) == 0) return std::max(1, std::stoi(token.substr(5)));
  return 50;
}

void run_token(Viewer& v, vtkRenderWindowInteractor* rwi, const std::string& t) {
  const int height = v.scene->window->GetSize()[1];
  if (t.rfind("wait:", 0) == 0) return;
  if (t.rfind("shot:", 0) == 0) {
    rwi->Render();
    write_png(v.scene->window, t.substr(5));
    std::cout << "script: wrote " << t.substr(5) << std::endl;
    return;
  }
  if (t.rfind("pick:", 0) == 0) {
    std::cout << show_pick(*v.scene, *v.chart, std::stoi(t.substr(5))) << std::endl;
    rwi->Render();
    return;
  }
  if (t.rfind("click:", 0) == 0) {
    int x = 0, y = 0;
    char comma = 0;
    std::istringstream in(t.substr(6));
    if (!(in >> x >> comma >> y) || comma != ',') throw InputError("--script: expected click:X,Y, got " + t);
    rwi->SetEventInformation(x, height - 1 - y, 0, 0, 'p', 1, "p");
    rwi->InvokeEvent(vtkCommand::CharEvent, nullptr);
    return;
  }
  const char key = t == "space" ? ' ' : t.size() == 1 ? t[0] : 0;
  if (!key) throw InputError("--script: unknown token '" + t + "' (keys, space, click:X,Y, pick:V, shot:F, wait:MS)");
  const std::string sym = key == 27 ? "Escape" : std::string(1, key);
  rwi->SetKeyEventInformation(0, 0, key, 1, sym.c_str());
  rwi->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
  rwi->InvokeEvent(vtkCommand::CharEvent, nullptr);
  rwi->InvokeEvent(vtkCommand::KeyReleaseEvent, nullptr);
}

void on_timer(vtkObject* caller, unsigned long, void* client, void*) {
  auto* v = static_cast<Viewer*>(client);
  auto* rwi = vtkRenderWindowInteractor::SafeDownCast(caller);
  if (v->next_token >= v->script.size()) return;
  const std::string token = v->script[v->next_token++];
  std::cout << "script: " << token << std::endl;
  try {
    run_token(*v, rwi, token);
  } catch (const InputError& e) {  // not through VTK's event loop: end it with the message
    std::cerr << "corticomap-view: " << e.what() << std::endl;
    v->exit_code = 2;
    rwi->TerminateApp();
    return;
  }
  if (v->next_token < v->script.size()) rwi->CreateOneShotTimer(delay_of(v->script[v->next_token]));
}

}  // namespace

bool apply_key(Scene& s, PickChart& c, char key) {
  auto opacity = [](vtkActor* a, double step) {
    if (a) a->GetProperty()->SetOpacity(std::clamp(a->GetProperty()->GetOpacity() + step, 0.0, 1.0));
  };
  const auto& d = *s.data;
  switch (key) {
    case 'a':
    case 'A':
      show_array(s, (s.state.array + (key == 'a' ? 1 : -1) + static_cast<int>(d.names.size())) %
                        static_cast<int>(d.names.size()));
      break;
    case 'm':
    case 'M':
      show_array(s, next_array(d, s.state.array, true, key == 'm' ? 1 : -1));
      break;
    case 's':
    case 'S':
      show_array(s, next_array(d, s.state.array, false, key == 's' ? 1 : -1));
      break;
    case '[':
      s.state.floor_given = true;
      set_floor(s, s.state.floor / 1.25);
      break;
    case ']':
      s.state.floor_given = true;
      set_floor(s, s.state.floor * 1.25);
      break;
    case 'h':
      toggle(s.head);
      break;
    case 't':
      toggle(s.sites);
      break;
    case 'o':
      toggle(s.spheres);
      if (s.spheres) s.response_bar->SetVisibility(s.spheres->GetVisibility());
      break;
    case 'c':
      s.state.coil_shown = !s.state.coil_shown;
      if (s.coil && s.state.site >= 0) s.coil->SetVisibility(s.state.coil_shown);
      break;
    case 'n':
    case 'N':
      if (!d.records) return false;
      s.state.site_given = true;
      set_site(s, (s.state.site + (key == 'n' ? 1 : -1) + static_cast<int>(d.records->poses.size())) %
                      static_cast<int>(d.records->poses.size()));
      break;
    case '-':
      opacity(s.head, -0.1);
      break;
    case '+':
    case '=':
      opacity(s.head, 0.1);
      break;
    case ',':
      opacity(s.cortex, -0.1);
      break;
    case '.':
      opacity(s.cortex, 0.1);
      break;
    case 'x':
      hide_pick(s, c);
      break;
    case 'v': {
      const char* order[] = {"lateral", "top", "front", "medial", "back", "hotspot"};
      int i = 0;
      while (i < 6 && s.state.camera != order[i]) ++i;
      set_camera(s, order[(i + 1) % 6]);
      break;
    }
    case 'r':
      set_camera(s, s.state.camera);
      break;
    default:
      return false;
  }
  if (key == 'a' || key == 'A' || key == 'm' || key == 'M' || key == 's' || key == 'S') refresh_pick(s, c);
  s.title->SetInput(title_text(s).c_str());
  return true;
}

void write_png(vtkRenderWindow* window, const std::string& path) {
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  write_output(path, [&](const std::string& tmp) {
    auto png = vtkSmartPointer<vtkPNGWriter>::New();
    png->SetFileName(tmp.c_str());
    png->SetInputConnection(grab->GetOutputPort());
    png->Write();
    if (png->GetErrorCode() != 0) throw_input_error(path, 0, "cannot write the PNG (is the folder writable?)");
  });
}

int run_interactive(Scene& scene, PickChart& chart, const std::string& script) {
  Viewer v;
  v.scene = &scene;
  v.chart = &chart;
  std::istringstream in(script);
  for (std::string t; in >> t;) v.script.push_back(t);

  auto help = vtkSmartPointer<vtkTextActor>::New();
  help->SetInput(kHelp);
  help->GetTextProperty()->SetColor(0.15, 0.15, 0.15);
  help->GetTextProperty()->SetFontSize(13);
  help->SetDisplayPosition(10, 8);
  scene.renderer->AddActor2D(help);

  auto rwi = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  rwi->SetRenderWindow(scene.window);
  auto style = vtkSmartPointer<ViewerStyle>::New();
  style->viewer = &v;
  rwi->SetInteractorStyle(style);
  rwi->Initialize();
  v.slider = floor_slider(v, rwi);
  auto timer = vtkSmartPointer<vtkCallbackCommand>::New();
  timer->SetCallback(on_timer);
  timer->SetClientData(&v);
  rwi->AddObserver(vtkCommand::TimerEvent, timer);
  scene.window->Render();
  if (!v.script.empty()) rwi->CreateOneShotTimer(std::max(200, delay_of(v.script[0])));
  rwi->Start();
  v.slider->EnabledOff();
  scene.window->Finalize();
  return v.exit_code;
}

}  // namespace cm::viewer
