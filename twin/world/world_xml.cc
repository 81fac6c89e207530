#include "twin/world/world_xml.h"

#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

#include "twin/io/number_format.h"

namespace ddp::twin {
namespace {

// significant digits of the numbers written into the XML
constexpr int kXmlDigits = 9;

// XML attribute value escaping (paths may hold &, <, quotes)
std::string Escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// One visual geom: never collides (contype = conaffinity = 0) and weighs nothing, so a mocap
// body's mass, the contacts and their order are those of its collision box alone.
class VisualGeoms {
 public:
  VisualGeoms(std::ostringstream* x, std::string body) : x_(x), body_(std::move(body)) {}

  void Add(const std::string& part, const char* type, int group, const char* rgba,
           std::initializer_list<double> size, const std::string& placement) {
    *x_ << "      <geom name=\"" << body_ << "_" << part << "\" type=\"" << type << "\" size=\"";
    const char* sep = "";
    for (const double v : size) {
      *x_ << sep << FormatGeneral(v, kXmlDigits);
      sep = " ";
    }
    *x_ << "\" " << placement << " contype=\"0\" conaffinity=\"0\" mass=\"0\" group=\"" << group
        << "\" rgba=\"" << rgba << "\"/>\n";
  }

 private:
  std::ostringstream* x_;
  std::string body_;
};

std::string Pos(double x, double y, double z) {
  return "pos=\"" + FormatGeneral(x, kXmlDigits) + " " + FormatGeneral(y, kXmlDigits) + " " +
         FormatGeneral(z, kXmlDigits) + "\"";
}

// Human proportions (as fractions of the height h): the head is 1/8 of the height, the
// shoulders 1/4 wide. A capsule body from the ground to the chin, a sphere head on top.
void AddPedestrian(double h, VisualGeoms* g) {
  const double head = h / 16.0, body = h / 8.0;
  g->Add("paint", "capsule", kAgentPaintGroup, "0.8 0.8 0.8 1", {body},
         "fromto=\"0 0 " + FormatGeneral(body, kXmlDigits) + " 0 0 " +
             FormatGeneral(h - 2.0 * head - body, kXmlDigits) + "\"");
  g->Add("head", "sphere", kAgentDetailGroup, "0.96 0.8 0.66 1", {head}, Pos(0, 0, h - head));
}

// A car's proportions (fractions of its height h, its length and width): wheels of radius
// 0.22 h at 0.32 of the length from the centre, a lower body to 0.55 h, a cabin above it set
// back from the front, whose windscreen (the light pane) shows which way the car faces.
void AddCar(double length, double width, double h, VisualGeoms* g) {
  const double wheel = 0.22 * h, tyre = 0.08 * width, cabin_z = 0.55 * h;
  const double bottom = 0.5 * wheel;
  g->Add("paint", "box", kAgentPaintGroup, "0.8 0.8 0.8 1",
         {0.5 * length, 0.5 * width - tyre, 0.5 * (cabin_z - bottom)},
         Pos(0, 0, 0.5 * (cabin_z + bottom)));
  const double cabin_back = -0.38 * length, cabin_front = 0.12 * length;
  g->Add("paint_cabin", "box", kAgentPaintGroup, "0.8 0.8 0.8 1",
         {0.5 * (cabin_front - cabin_back), 0.4 * width, 0.5 * (h - cabin_z)},
         Pos(0.5 * (cabin_front + cabin_back), 0, 0.5 * (h + cabin_z)));
  g->Add("windscreen", "box", kAgentDetailGroup, "0.75 0.9 1 1",
         {0.01 * length, 0.36 * width, 0.4 * (h - cabin_z)},
         Pos(cabin_front, 0, 0.5 * (h + cabin_z)));
  for (int i = 0; i < 4; ++i) {
    const double x = (i < 2 ? 0.32 : -0.32) * length;
    const double y = (i % 2 == 0 ? 1.0 : -1.0) * (0.5 * width - tyre);
    g->Add("wheel" + std::to_string(i), "cylinder", kAgentDetailGroup, "0.08 0.08 0.08 1",
           {wheel, tyre}, Pos(x, y, wheel) + " euler=\"1.5707963 0 0\"");
  }
}

}  // namespace

std::string AgentBodyName(int i) { return "agent" + std::to_string(i); }

std::string ComposeWorldXml(const std::filesystem::path& car_xml,
                            const std::filesystem::path& scene_xml,
                            const std::vector<AgentBody>& agents, double scale,
                            bool visual_bodies) {
  std::ostringstream x;
  x << "<mujoco model=\"ddplan_world\">\n";
  x << "  <include file=\"" << Escape(std::filesystem::absolute(car_xml).string()) << "\"/>\n";
  x << "  <include file=\"" << Escape(std::filesystem::absolute(scene_xml).string()) << "\"/>\n";
  x << "  <worldbody>\n";
  for (size_t i = 0; i < agents.size(); ++i) {
    const AgentBody& a = agents[i];
    const double h = BodyHeight(a.kind);
    const char* rgba = a.kind == AgentKind::kPedestrian ? "0.9 0.5 0.1 1" : "0.8 0.1 0.1 1";
    const std::string name = AgentBodyName(static_cast<int>(i));
    x << "    <body name=\"" << name << "\" mocap=\"true\" pos=\""
      << FormatGeneral(1000.0 + 10.0 * i, kXmlDigits) << " 0 0\">\n";
    // the collision box, hidden (group 3, as car.xml's collision tyres): what is drawn is the
    // visual body below
    x << "      <geom name=\"" << name << "\" type=\"box\" size=\""
      << FormatGeneral(0.5 * a.length, kXmlDigits) << " "
      << FormatGeneral(0.5 * a.width, kXmlDigits) << " " << FormatGeneral(0.5 * h, kXmlDigits)
      << "\" pos=\"0 0 " << FormatGeneral(0.5 * h, kXmlDigits) << "\" contype=\"" << kAgentContype
      << "\" conaffinity=\"" << kAgentConaffinity << "\" group=\"3\" rgba=\"" << rgba << "\"/>\n";
    VisualGeoms visual(&x, name);
    const double height = VisualHeight(a.kind, scale);
    if (!visual_bodies) {
      // drawn by nobody: the collision box alone
    } else if (a.kind == AgentKind::kPedestrian) {
      AddPedestrian(height, &visual);
    } else {
      AddCar(a.length, a.width, height, &visual);
    }
    x << "    </body>\n";
  }
  x << "  </worldbody>\n";
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace ddp::twin
