#include "twin/world/world_xml.h"

#include <sstream>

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

}  // namespace

std::string AgentBodyName(int i) { return "agent" + std::to_string(i); }

std::string ComposeWorldXml(const std::filesystem::path& car_xml,
                            const std::filesystem::path& scene_xml,
                            const std::vector<AgentBody>& agents) {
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
    x << "      <geom name=\"" << name << "\" type=\"box\" size=\""
      << FormatGeneral(0.5 * a.length, kXmlDigits) << " "
      << FormatGeneral(0.5 * a.width, kXmlDigits) << " " << FormatGeneral(0.5 * h, kXmlDigits)
      << "\" pos=\"0 0 " << FormatGeneral(0.5 * h, kXmlDigits) << "\" contype=\"" << kAgentContype
      << "\" conaffinity=\"" << kAgentConaffinity << "\" rgba=\"" << rgba << "\"/>\n";
    x << "    </body>\n";
  }
  x << "  </worldbody>\n";
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace ddp::twin
