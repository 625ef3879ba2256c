#include "view/replay_page.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "view/web_assets.h"

namespace mtac::view {
namespace {

std::string Base64(const void* data, size_t size) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const unsigned v =
        (b[i] << 16) | (i + 1 < size ? b[i + 1] << 8 : 0) | (i + 2 < size ? b[i + 2] : 0);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < size ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < size ? kDigits[v & 63] : '=';
  }
  return out;
}

template <class T>
std::string Base64(const std::vector<T>& v) {
  return Base64(v.data(), v.size() * sizeof(T));
}

// A JSON string literal that is also safe inside a <script> element.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '<') {
      out += "\\u003c";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", x);
  return buf;
}

std::string Names(const std::vector<std::string>& names) {
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + Quoted(names[i]);
  return out + "]";
}

std::string Data(const Replay& r) {
  std::ostringstream s;
  s << "{\"title\": " << Quoted(r.title) << ", \"outcome\": " << Quoted(r.outcome)
    << ", \"dt_s\": " << Number(r.dt_s) << ", \"frames\": " << r.num_frames
    << ", \"bodies\": " << Names(r.body_names) << ", \"feet\": " << Names(r.foot_names)
    << ", \"expert_names\": " << Names(r.expert_names) << ", \"shapes\": [";
  for (size_t i = 0; i < r.shapes.size(); ++i) {
    const ReplayShape& sh = r.shapes[i];
    s << (i ? ", " : "") << "{\"kind\": \"" << (sh.capsule ? "capsule" : "sphere")
      << "\", \"radius_m\": " << Number(sh.radius_m) << ", \"length_m\": " << Number(sh.length_m)
      << ", \"body\": " << sh.body << ", \"foot\": " << sh.foot << ", \"X_BS\": [";
    for (int k = 0; k < 7; ++k) s << (k ? ", " : "") << Number(sh.X_BS[k]);
    s << "]}";
  }
  const ReplayTerrain& t = r.terrain;
  s << "], \"poses\": \"" << Base64(r.X_GB) << "\", \"contact\": \"" << Base64(r.foot_contact)
    << "\", \"command\": \"" << Base64(r.command) << "\", \"v_GB_B\": \"" << Base64(r.v_GB_B)
    << "\", \"expert\": \"" << Base64(r.active_expert) << "\", \"scan_points\": " << r.scan_points
    << ", \"scan\": \"" << Base64(r.scan_G) << "\", \"terrain\": {\"nx\": " << t.nx
    << ", \"ny\": " << t.ny << ", \"origin\": [" << Number(t.origin_x_m) << ", "
    << Number(t.origin_y_m) << "], \"cell\": " << Number(t.cell_size_m) << ", \"heights\": \""
    << Base64(t.height_m) << "\", \"shift_x\": \"" << Base64(t.shift_x) << "\", \"shift_y\": \""
    << Base64(t.shift_y) << "\"}, \"course\": {\"start_x_m\": " << Number(r.start_x_m)
    << ", \"finish_x_m\": " << Number(r.finish_x_m) << ", \"y_min_m\": " << Number(r.y_min_m)
    << ", \"y_max_m\": " << Number(r.y_max_m) << "}}";
  return s.str();
}

// Text for a <script> element: "</script" inside it would end the element early.
std::string ScriptSafe(std::string_view text) {
  std::string out(text);
  for (size_t at = out.find("</script"); at != std::string::npos; at = out.find("</script", at))
    out.replace(at, 2, "<\\/");
  return out;
}

std::string HtmlEscaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string ReplayPage(const Replay& replay) {
  if (!HaveThreeJs())
    throw Error(
        "mtac was built without three.js, so it cannot write replay pages; run "
        "scripts/install_web_deps.sh and rebuild");
  const size_t frames = replay.num_frames, bodies = replay.body_names.size();
  if (replay.X_GB.size() != frames * bodies * 7 ||
      replay.foot_contact.size() != frames * replay.foot_names.size() ||
      replay.command.size() != frames * 3 || replay.v_GB_B.size() != frames * 3 ||
      replay.active_expert.size() != frames ||
      replay.scan_G.size() != frames * replay.scan_points * 3)
    throw Error("replay page: the trial's arrays do not match its " + std::to_string(frames) +
                " frames");
  std::string licence(ThreeJsLicense());
  for (size_t at = licence.find("--"); at != std::string::npos; at = licence.find("--", at))
    licence.replace(at, 2, "- -");  // "--" may not appear inside an HTML comment
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << HtmlEscaped(replay.title) << "</title>\n"
       << "<!-- Replay written by mtac view. It embeds three.js (https://threejs.org), under this "
          "licence:\n"
       << licence << "\n-->\n<style>\n"
       << "html, body { margin: 0; height: 100%; font: 13px sans-serif; background: #f4f4f0; }\n"
       << "#view { position: absolute; top: 72px; bottom: 0; left: 0; right: 0; }\n"
       << "#bar { height: 72px; padding: 4px 8px; box-sizing: border-box; }\n"
       << "#time { width: 40%; vertical-align: middle; }\n"
       << "#errors { color: #b00; white-space: pre; position: absolute; bottom: 0; }\n"
       << "body.filmstrip #bar { display: none; }\nbody.filmstrip #view { top: 0; }\n"
       << ".panel-label { position: absolute; top: 4px; font: 12px sans-serif; color: #222; "
          "background: rgba(255, 255, 255, 0.7); padding: 1px 4px; }\n"
       << "</style>\n</head>\n<body>\n<div id=\"bar\"><b>" << HtmlEscaped(replay.title)
       << "</b><br><button id=\"play\">pause</button> <input id=\"time\" type=\"range\" min=\"0\" "
          "value=\"0\"> speed <select id=\"speed\"><option>0.25</option><option>0.5</option>"
          "<option selected>1</option><option>2</option><option>4</option></select> "
          "<button id=\"camera\">follow / side</button> <span id=\"status\"></span></div>\n"
       << "<div id=\"view\"></div>\n<div id=\"errors\"></div>\n"
       << "<script id=\"three-module\" type=\"text/plain\">" << ScriptSafe(ThreeJsModule())
       << "</script>\n<script>window.MTAC_REPLAY = " << Data(replay) << ";</script>\n"
       << "<script type=\"module\">" << ScriptSafe(ReplayScript()) << "</script>\n"
       << "</body>\n</html>\n";
  return page.str();
}

}  // namespace mtac::view
