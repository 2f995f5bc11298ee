// Xface .fdp files (fae/model/xface_fdp.hpp, docs/formats/xface-fdp.md), read with pugixml.
#include "fae/model/xface_fdp.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace fae {
namespace {

// 1-based line of a byte offset.
int line_of(std::string_view text, std::ptrdiff_t offset) {
  if (offset < 0) return 0;
  const auto end = std::min<std::size_t>(static_cast<std::size_t>(offset), text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::ptrdiff_t(end), '\n'));
}

bool parse_int(std::string_view s, long long& out) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

bool parse_double(std::string_view s, double& out) {
  // from_chars for double is in GCC 11+; strtod would read locale-dependent text.
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size() && std::isfinite(out);
}

}  // namespace

bool is_xface_fdp(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".fdp";
}

Expected<XfaceFdp> parse_xface_fdp(std::string_view text, const std::string& source,
                                   const std::filesystem::path& directory) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed)
    return make_error(ErrorCode::parse,
                      fmt::format("{}:{}: not XML: {} (byte {})", source, line_of(text, parsed.offset),
                                  parsed.description(), parsed.offset));
  const pugi::xml_node root = doc.child("xfdp");
  if (!root)
    return make_error(ErrorCode::parse, fmt::format("{}: not an Xface FDP file: no <xfdp> element", source));
  auto at = [&](const pugi::xml_node& n) {
    return fmt::format("{}:{}", source, line_of(text, n.offset_debug()));
  };
  XfaceFdp out;
  out.source = source;
  out.directory = directory;
  out.version = root.child("head").child("file").attribute("version").value();
  for (pugi::xml_node entity : root.child("source").children("entity"))
    if (std::string_view(entity.attribute("alias").value()) == "Rest")
      if (const char* f = entity.child("mesh").attribute("file").value(); *f) out.mesh = f;

  for (pugi::xml_node n : root.children("fdp")) {
    XfacePoint p;
    p.line = line_of(text, n.offset_debug());
    const pugi::xml_attribute name = n.attribute("name"), index = n.attribute("index");
    if (!name)
      return make_error(ErrorCode::parse, at(n) + ": <fdp> without a name (a feature point such as 2.1)");
    auto id = parse_feature_point(name.value());
    if (!id)
      return make_error(ErrorCode::parse, fmt::format("{}: '{}' is not an MPEG-4 feature point (2.1 .. 11.6)",
                                                      at(n), name.value()));
    p.id = *id;
    long long v = -1;
    if (!index || !parse_int(index.value(), v) || v < 0 || v > std::numeric_limits<int>::max())
      return make_error(
          ErrorCode::parse,
          fmt::format("{}: feature point {}: index '{}' is not a vertex index (an integer, 0-based)", at(n),
                      p.id.str(), index ? index.value() : ""));
    p.vertex = static_cast<int>(v);
    p.affects = n.attribute("affects").value();
    if (std::any_of(out.points.begin(), out.points.end(), [&](const XfacePoint& q) { return q.id == p.id; }))
      return make_error(ErrorCode::parse,
                        fmt::format("{}: feature point {} is given twice", at(n), p.id.str()));
    std::istringstream list(n.child("indices").text().get());
    for (std::string item; list >> item;) {
      long long i = -1;
      if (!parse_int(item, i) || i < 0 || i > std::numeric_limits<int>::max())
        return make_error(ErrorCode::parse,
                          fmt::format("{}: feature point {}: '{}' in <indices> is not a vertex index",
                                      at(n.child("indices")), p.id.str(), item));
      p.indices.push_back(static_cast<int>(i));
    }
    for (pugi::xml_node inf : n.children("influence")) {
      long long fap = -1;
      double weight = 0;
      if (!parse_int(inf.attribute("fap").value(), fap) || fap < 0 || fap > 67)
        return make_error(ErrorCode::parse,
                          fmt::format("{}: feature point {}: influence fap '{}' is not a FAP index 0 .. 67 "
                                      "(0-based)",
                                      at(inf), p.id.str(), inf.attribute("fap").value()));
      if (!parse_double(inf.attribute("weight").value(), weight))
        return make_error(ErrorCode::parse,
                          fmt::format("{}: feature point {}: influence weight '{}' is not a "
                                      "finite number",
                                      at(inf), p.id.str(), inf.attribute("weight").value()));
      p.influences.push_back({static_cast<int>(fap) + 1, inf.attribute("type").value(), weight});
    }
    out.points.push_back(std::move(p));
  }
  if (out.points.empty())
    return make_error(ErrorCode::parse, fmt::format("{}: no <fdp> feature points in the file", source));
  return out;
}

Expected<void> check_xface_indices(const XfaceFdp& fdp, long long vertex_count) {
  for (const XfacePoint& p : fdp.points)
    if (p.vertex >= vertex_count)
      return make_error(ErrorCode::parse,
                        fmt::format("{}:{}: feature point {}: index {} is past the mesh (it has "
                                    "{} vertices; indices are 0-based)",
                                    fdp.source, p.line, p.id.str(), p.vertex, vertex_count));
  return {};
}

std::string format_xface_fdp(const XfaceFdp& fdp) {
  pugi::xml_document doc;
  pugi::xml_node root = doc.append_child("xfdp");
  root.append_child("head").append_child("file").append_attribute("version") =
      fdp.version.empty() ? "0.2" : fdp.version.c_str();
  if (!fdp.mesh.empty()) {
    pugi::xml_node entity = root.append_child("source").append_child("entity");
    entity.append_attribute("alias") = "Rest";
    entity.append_attribute("category") = "Expression";
    pugi::xml_node mesh = entity.append_child("mesh");
    mesh.append_attribute("file") = fdp.mesh.string().c_str();
    mesh.append_attribute("format") =
        fdp.mesh.extension()
            .string()
            .substr(std::min<std::size_t>(1, fdp.mesh.extension().string().size()))
            .c_str();
  }
  for (const XfacePoint& p : fdp.points) {
    pugi::xml_node n = root.append_child("fdp");
    n.append_attribute("name") = p.id.str().c_str();
    n.append_attribute("index") = p.vertex;
    n.append_attribute("affects") = p.affects.c_str();
    std::string list;
    for (int v : p.indices) list += fmt::format("{}{}", list.empty() ? "" : " ", v);
    n.append_child("indices").text() = list.c_str();
    for (const XfaceInfluence& inf : p.influences) {
      pugi::xml_node i = n.append_child("influence");
      i.append_attribute("fap") = inf.fap - 1;
      i.append_attribute("type") = inf.type.c_str();
      i.append_attribute("weight") = fmt::format("{}", inf.weight).c_str();
    }
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

Expected<XfaceFdp> read_xface_fdp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error(ErrorCode::io, file.string() + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_xface_fdp(text.str(), file.string(), file.parent_path());
}

}  // namespace fae
