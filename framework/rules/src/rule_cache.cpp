#include "fae/rules/rule_cache.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <type_traits>

#include "fae/model/model_io.hpp"

namespace fae {
namespace {

// ---- the key: two 64-bit FNV-1a streams over everything the rules depend on ----------------

struct Hasher {
  std::uint64_t a = 0xcbf29ce484222325ull, b = 0x84222325cbf29ce4ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      a = (a ^ p[i]) * 0x100000001b3ull;
      b = (b ^ p[i] ^ (i & 0xff)) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull;
    }
  }
  void text(std::string_view s) {
    const std::uint64_t n = s.size();
    bytes(&n, sizeof n);
    bytes(s.data(), s.size());
  }
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  // A file's size and modification time (the file itself may be large: a program).
  void file_stamp(const std::filesystem::path& file) {
    std::error_code ec;
    text(file.string());
    value(static_cast<std::uint64_t>(std::filesystem::file_size(file, ec)));
    value(static_cast<std::int64_t>(std::filesystem::last_write_time(file, ec).time_since_epoch().count()));
  }
  std::string hex() const { return fmt::format("{:016x}{:016x}", a, b); }
};

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- bytes ------------------------------------------------------------------------------

struct Out {
  std::string s;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    s.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void list(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void text(std::string_view t) {
    put(static_cast<std::uint64_t>(t.size()));
    s.append(t);
  }
};

struct In {
  std::string_view s;
  std::size_t at = 0;
  bool ok = true;
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    if (!ok || s.size() - at < sizeof v) {
      ok = false;
      return v;
    }
    std::memcpy(&v, s.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  template <class T>
  std::vector<T> list() {
    const auto n = get<std::uint64_t>();
    if (!ok || n > (s.size() - at) / sizeof(T)) {
      ok = false;
      return {};
    }
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), s.data() + at, n * sizeof(T));
    at += n * sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    if (!ok || n > s.size() - at) {
      ok = false;
      return {};
    }
    std::string t(s.substr(at, n));
    at += n;
    return t;
  }
};

struct RuleHead {  // the fixed part of a Rule
  std::int32_t fap;
  std::uint8_t kind, stage;
  float axis[3], pivot[3], low, high;
};
struct CertifiedRecord {
  double low, high;
  std::int32_t face_low, face_high;
  std::uint8_t neighbour_low, neighbour_high;
};

}  // namespace

Expected<std::string> rule_cache_key(const FaceModel& model, const Registry& registry,
                                     const RuleOptions& options) {
  Hasher h;
  h.text(kRuleCacheMagic);
  h.value(kRuleCacheFormat);
  // The model as its files hold it, and its positions exactly.
  std::error_code ec;
  const auto dir = std::filesystem::temp_directory_path(ec) /
                   fmt::format("fae-key-{}-{}", ::getpid(), std::random_device{}());
  std::filesystem::create_directories(dir, ec);
  if (ec)
    return make_error(ErrorCode::io,
                      fmt::format("rule cache: cannot create {}: {}", dir.string(), ec.message()));
  auto saved = save_model(model, dir / "model.yaml", dir / "mesh.obj");
  if (saved) {
    h.text(read_all(dir / "model.yaml"));
    h.text(read_all(dir / "mesh.obj"));
  }
  std::filesystem::remove_all(dir, ec);
  if (!saved) return saved.error();
  h.bytes(model.mesh.V.data(), static_cast<std::size_t>(model.mesh.V.size()) * sizeof(double));
  // The options.
  h.text(options.weighting);
  for (const auto& [fap, movement] : options.movement) {
    h.value(fap);
    h.text(movement);
  }
  h.value(options.reach);
  h.value(options.reach_margin);
  h.value(options.reach_strain);
  h.value(options.lip_contact);
  h.value(options.lid_contact);
  // The plugins rules are made by, and FAE's own code.
  for (PluginKind kind : {PluginKind::movement, PluginKind::weighting})
    for (const PluginEntry* e : registry.of_kind(kind)) {
      h.text(e->descriptor->id);
      h.text(e->descriptor->version);
      h.text(e->origin);
      if (e->origin != "built-in") h.file_stamp(e->origin);
    }
  h.file_stamp(std::filesystem::read_symlink("/proc/self/exe", ec));
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&generate_rules), &info) && info.dli_fname)
    h.file_stamp(std::filesystem::absolute(info.dli_fname, ec));
  return h.hex();
}

std::string write_rule_cache(const RuleSet& r, const std::string& key, const Diagnostics& warnings) {
  Out o;
  o.s.append(kRuleCacheMagic);
  o.put(kRuleCacheFormat);
  o.text(key);
  o.put(static_cast<std::uint64_t>(r.rules.size()));
  for (const Rule& rule : r.rules) {
    RuleHead head;
    std::memset(&head, 0, sizeof head);  // (no stray padding bytes in the file)
    head.fap = rule.fap;
    head.kind = static_cast<std::uint8_t>(rule.kind);
    head.stage = static_cast<std::uint8_t>(rule.stage);
    for (int c = 0; c < 3; ++c) head.axis[c] = rule.axis[c], head.pivot[c] = rule.pivot[c];
    head.low = rule.low;
    head.high = rule.high;
    o.put(head);
    o.list(rule.borders);
    o.list(rule.vertices);
    o.list(rule.table);
    o.list(rule.profile);
  }
  o.put(r.count);
  o.put(r.fapu);
  o.put(static_cast<std::uint64_t>(r.vertex_count));
  o.list(r.lip_contact.knots);
  o.list(r.lip_contact.followers);
  o.list(r.lid_contact.eyes);
  o.list(r.joints.joints);
  o.list(r.joints.triples);
  for (const CertifiedRange& c : r.certified) {
    CertifiedRecord rec;
    std::memset(&rec, 0, sizeof rec);
    rec.low = c.low, rec.high = c.high, rec.face_low = c.face_low, rec.face_high = c.face_high;
    rec.neighbour_low = c.neighbour_low, rec.neighbour_high = c.neighbour_high;
    o.put(rec);
  }
  o.put(r.reach);
  o.put(static_cast<std::uint64_t>(warnings.items().size()));
  for (const Diagnostic& d : warnings.items()) {
    o.text(d.where);
    o.text(d.message);
  }
  return std::move(o.s);
}

Expected<RuleSet> read_rule_cache(std::string_view bytes, const std::string& where, const std::string& key,
                                  Diagnostics& warnings) {
  In in{bytes};
  auto fail = [&](std::string_view what) {
    return make_error(ErrorCode::invalid_argument, fmt::format("{}: byte {}: {}", where, in.at, what));
  };
  if (bytes.substr(0, kRuleCacheMagic.size()) != kRuleCacheMagic) return fail("not an FAE rule cache file");
  in.at = kRuleCacheMagic.size();
  if (const auto format = in.get<std::uint32_t>(); format != kRuleCacheFormat)
    return fail(fmt::format("format {}, expected {}", format, kRuleCacheFormat));
  if (in.text() != key) return fail("made under another key");
  RuleSet r;
  const auto n = in.get<std::uint64_t>();
  if (!in.ok || n > bytes.size()) return fail("truncated rule count");
  for (std::uint64_t i = 0; i < n && in.ok; ++i) {
    const auto head = in.get<RuleHead>();
    Rule rule;
    rule.fap = head.fap;
    rule.kind = static_cast<RuleKind>(head.kind);
    rule.stage = static_cast<RuleStage>(head.stage);
    rule.axis = Eigen::Vector3f(head.axis[0], head.axis[1], head.axis[2]);
    rule.pivot = Eigen::Vector3f(head.pivot[0], head.pivot[1], head.pivot[2]);
    rule.low = head.low;
    rule.high = head.high;
    rule.borders = in.list<float>();
    rule.vertices = in.list<std::int32_t>();
    rule.table = in.list<float>();
    rule.profile = in.list<float>();
    if (!in.ok) break;
    // What the animator relies on: a known kind and stage, FAP in range, borders with 0, the
    // table's size, vertices in range.
    const bool sized = rule.borders.size() >= 2 &&
                       rule.table.size() == rule.vertices.size() * rule.vertex_stride() &&
                       (rule.profile.empty() || static_cast<int>(rule.profile.size()) == rule.intervals());
    if (head.kind > 1 || head.stage > 2 || rule.fap < 1 || rule.fap > kFapCount || !sized ||
        std::find(rule.borders.begin(), rule.borders.end(), 0.0f) == rule.borders.end() ||
        !std::is_sorted(rule.borders.begin(), rule.borders.end()))
      return fail(fmt::format("rule {} (FAP {}) is not well formed", i, rule.fap));
    r.rules.push_back(std::move(rule));
  }
  r.count = in.get<decltype(r.count)>();
  r.fapu = in.get<Fapu>();
  r.vertex_count = static_cast<std::size_t>(in.get<std::uint64_t>());
  r.lip_contact.knots = in.list<LipContact::Knot>();
  r.lip_contact.followers = in.list<LipContact::Follower>();
  r.lid_contact.eyes = in.list<LidContact::Eye>();
  r.joints.joints = in.list<JointLimits::Joint>();
  r.joints.triples = in.list<JointLimits::Triple>();
  for (CertifiedRange& c : r.certified) {
    const auto rec = in.get<CertifiedRecord>();
    c = {rec.low, rec.high, rec.face_low, rec.face_high, rec.neighbour_low != 0, rec.neighbour_high != 0};
  }
  r.reach = in.get<decltype(r.reach)>();
  Diagnostics kept;
  const auto w = in.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < w && in.ok; ++i) {
    std::string a = in.text(), b = in.text();
    kept.warn(std::move(a), std::move(b));
  }
  if (!in.ok) return fail("truncated");
  if (in.at != bytes.size()) return fail("bytes after the end");
  // Every index the animator follows: vertices, knots, FAP numbers.
  const auto nv = static_cast<std::int64_t>(r.vertex_count);
  auto vertex_ok = [&](std::int64_t v, bool none_ok) { return (none_ok && v == -1) || (v >= 0 && v < nv); };
  auto fap_ok = [](int n) { return n >= 1 && n <= kFapCount; };
  for (const Rule& rule : r.rules)
    for (std::int32_t v : rule.vertices)
      if (!vertex_ok(v, false))
        return fail(fmt::format("FAP {} moves vertex {}, the model has {}", rule.fap, v, r.vertex_count));
  for (const auto& k : r.lip_contact.knots)
    if (!vertex_ok(k.upper, true) || !vertex_ok(k.lower, true))
      return fail("a lip contact knot's vertex is out of range");
  for (const auto& f : r.lip_contact.followers)
    if (!vertex_ok(f.vertex, false) || std::size_t(f.segment) + 1 >= r.lip_contact.knots.size())
      return fail("a lip contact follower is out of range");
  for (const auto& e : r.lid_contact.eyes)
    if (!fap_ok(e.top) || !fap_ok(e.bottom)) return fail("a lid contact's FAP is out of range");
  for (const auto& j : r.joints.joints)
    if (!fap_ok(j.a) || !fap_ok(j.b)) return fail("a joint limit's FAP is out of range");
  for (const auto& t : r.joints.triples)
    for (int n : t.fap)
      if (!fap_ok(n)) return fail("a joint limit's FAP is out of range");
  r.joints.index();
  for (const auto& d : kept.items()) warnings.warn(d.where, d.message);
  return r;
}

std::filesystem::path default_rule_cache_directory(const std::string& model_source) {
  std::error_code ec;
  const std::filesystem::path source(model_source);
  if (!model_source.empty() && std::filesystem::is_regular_file(source, ec))
    return std::filesystem::absolute(source, ec).parent_path() / ".fae-cache";
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "fae";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "fae";
  return std::filesystem::temp_directory_path(ec) / "fae-cache";
}

Expected<CachedRules> cached_rules(const FaceModel& model, const Registry& registry,
                                   const RuleOptions& options, Diagnostics& diagnostics,
                                   const RuleCacheOptions& cache) {
  CachedRules out;
  if (!cache.enabled) {
    auto rules = generate_rules(model, registry, options, diagnostics);
    if (!rules) return rules.error();
    out.rules = std::move(*rules);
    return out;
  }
  auto key = rule_cache_key(model, registry, options);
  if (!key) return key.error();
  out.file = cache.directory / fmt::format("rules-{}.bin", *key);
  std::error_code ec;
  // (A file that cannot be opened is a plain miss: none yet, or another process just removed it.)
  if (std::ifstream probe(out.file, std::ios::binary);
      probe && std::filesystem::is_regular_file(out.file, ec)) {
    std::ostringstream content;
    content << probe.rdbuf();
    Diagnostics replayed;
    auto read = read_rule_cache(content.str(), out.file.string(), *key, replayed);
    if (read && read->vertex_count == static_cast<std::size_t>(model.mesh.vertex_count())) {
      for (const auto& d : replayed.items()) diagnostics.warn(d.where, d.message);
      std::filesystem::last_write_time(out.file, std::filesystem::file_time_type::clock::now(),
                                       ec);  // used last
      out.rules = std::move(*read);
      out.hit = true;
      return out;
    }
    diagnostics.warn(out.file.string(),
                     fmt::format("rule cache not used ({}); making the rules anew",
                                 read ? std::string("another vertex count") : read.error().message));
  }
  Diagnostics generation;
  auto rules = generate_rules(model, registry, options, generation);
  for (const auto& d : generation.items()) diagnostics.warn(d.where, d.message);
  if (!rules) return rules.error();
  out.rules = std::move(*rules);
  // Written to a temporary name, then renamed: a reader never sees half a file.
  std::filesystem::create_directories(cache.directory, ec);
  const auto part = out.file.string() + fmt::format(".{}.part", ::getpid());
  {
    std::ofstream f(part, std::ios::binary);
    const std::string bytes = write_rule_cache(out.rules, *key, generation);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) ec = std::make_error_code(std::errc::io_error);
  }
  if (!ec) std::filesystem::rename(part, out.file, ec);
  if (ec) {
    std::filesystem::remove(part, ec);
    out.not_kept = make_error(ErrorCode::io, fmt::format("rule cache: cannot write {}", out.file.string()));
    return out;
  }
  // The folder keeps the kRuleCacheFiles used last (a rebuild of FAE makes every older key stale).
  std::vector<std::pair<std::filesystem::file_time_type, std::filesystem::path>> files;
  for (const auto& e : std::filesystem::directory_iterator(cache.directory, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("rules-", 0) == 0 && e.path().extension() == ".bin")
      files.emplace_back(std::filesystem::last_write_time(e.path(), ec), e.path());
  }
  std::sort(files.begin(), files.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  for (std::size_t i = kRuleCacheFiles; i < files.size(); ++i) std::filesystem::remove(files[i].second, ec);
  return out;
}

}  // namespace fae
