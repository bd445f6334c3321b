// pendular-force: evaluate a capillary force law on the rows of a CSV file.
//
//   pendular-force --law NAME [options] FILE        (FILE, or - for standard input)
//   pendular-force --list
//
// Laws: the closed forms of force/capillary/registry.hpp, and the meniscus laws
// young-laplace (exact, solved per row; --tolerance), toroidal (circle-arc
// meridian at constant volume) and tabulated (the exact solution tabulated once
// and interpolated; --table-size, default the library's table_size{}, cached in
// ${XDG_CACHE_HOME:-$HOME/.cache}/pendular/ unless --table FILE names the file).
//
// Input: CSV, a header naming at least R1,R2,V,gamma,s and one of theta (radians)
// or theta_deg (degrees), in any order; other columns are passed through. SI units.
// Blank lines and lines starting with '#' are skipped (so an output can be read back).
// Output: a '#' line stating the columns' units and the sign, the input header with
// f_N appended, and each row with f_N: the force on sphere 2 along n in newtons,
// > 0 repulsion, < 0 attraction (the library's f, docs/conventions.md), so capillary
// forces are <= 0.
// Errors: one line on stderr, "pendular-force: FILE:LINE: column K (NAME): reason";
// exit status 2 for bad input (a field, a value outside a law's range, a force that
// is not finite, no rows), 64 for usage, 74 if the output cannot be written
// (tools/cli.hpp).
#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pendular/core/text.hpp>
#include <pendular/force/capillary/gorge.hpp>
#include <pendular/force/capillary/registry.hpp>
#include <pendular/force/capillary/tabulated.hpp>
#include <pendular/force/capillary/young_laplace_law.hpp>

#include "cli.hpp"

namespace {

using namespace pendular;

constexpr const char* program = "pendular-force";
constexpr const char* sign_note = "f_N: force on sphere 2 along n [N], > 0 repulsion, < 0 attraction";

// The input columns, in the order the laws take them.
enum col : std::size_t { R1, R2, theta, V, gamma, s, n_cols };
constexpr std::array<std::string_view, n_cols> col_names = {"R1", "R2", "theta", "V", "gamma", "s"};
constexpr std::array<std::string_view, n_cols> col_units = {"m", "m", "rad", "m^3", "N/m", "m"};

// A law bound to one liquid (gamma, theta): the force of one pair at one gap.
using bound_law = std::function<double(double R1, double R2, double V, double s)>;
using law_factory = std::function<bound_law(double gamma, double theta)>;

struct options {
  std::string law;
  std::optional<bridge::rupture_rule> rupture;
  force::overlap_policy overlap = force::overlap_policy::contact_value;
  double tolerance = 1e-8;
  std::string table_size = "large";
  std::string table_file;
  bool tolerance_given = false, table_given = false;
};

template <class Law>
bound_law bind(Law law) {
  return [law = std::move(law)](double R1, double R2, double V, double s) { return law(law.pair(R1, R2, V), s); };
}

// ---- the tabulated law's table ------------------------------------------------

// The table sizes --table-size names; "large" is the library's default table.
struct table_choice {
  std::string_view name;
  force::table_size size;
};
constexpr force::table_size library_default{};
constexpr std::array<table_choice, 3> table_choices = {{
    {"small", {7, 3, 3, 8}},
    {"medium", {9, 4, 5, 16}},
    {"large", library_default},
}};
static_assert(force::tabulated<>::gap_intervals == library_default.n_gap,
              "the tool's default table must be the library's");

std::string size_text(const force::table_size& n) {
  return std::to_string(n.n_v) + "x" + std::to_string(n.n_r) + "x" + std::to_string(n.n_theta) + "x" +
         std::to_string(n.n_gap);
}

// A file error as "FILE: reason" (a table file has no lines to name).
std::string file_message(const std::exception& e) {
  if (const auto* p = dynamic_cast<const parse_error*>(&e); p && p->line() <= 0) return p->source() + ": " + p->reason();
  return cli::options::strip(e.what());
}

std::shared_ptr<const force::capillary_table> get_table(const options& o, const table_choice& c) {
  const bool named = !o.table_file.empty();
  std::string file = o.table_file, why_not;
  if (!named)
    if (const auto dir = sealed::cache_dir(why_not)) file = (*dir / ("capillary-table-" + size_text(c.size) + ".bin")).string();
  // An existing file must hold this table (a truncated, foreign or other-size file is
  // an error and is never overwritten); a missing one is built and saved.
  std::error_code ec;
  if (!file.empty() && std::filesystem::exists(std::filesystem::symlink_status(file, ec))) {
    force::capillary_table t;
    try {
      t = force::capillary_table::load(file);
    } catch (const parse_error& e) {
      throw cli::failure(cli::bad_input, "table " + file_message(e) +
                                             " (left unchanged: delete it or pass another --table file)");
    }
    if (!t.matches(force::table_domain{}, c.size))
      throw cli::failure(cli::bad_input, "table " + file + " holds a table of " + size_text(t.size()) +
                                             " nodes or another domain, not the " + size_text(c.size) +
                                             " of --table-size " + std::string(c.name) +
                                             " (left unchanged: delete it or pass another --table file)");
    return std::make_shared<const force::capillary_table>(std::move(t));
  }
  if (named) {  // before seconds of work: can the file be written where it is named?
    const auto dir = std::filesystem::absolute(file, ec).parent_path();
    if (ec || !std::filesystem::is_directory(dir, ec))
      throw cli::write_error("cannot save the table: " + file + ": the directory " + dir.string() + " does not exist");
  }
  std::fprintf(stderr, "%s: building the %s capillary table (%s nodes, once: this takes seconds) for %s\n",
               program, std::string(c.name).c_str(), size_text(c.size).c_str(),
               file.empty() ? "this run only" : file.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  auto t = force::capillary_table::build(force::table_domain{}, c.size);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string where = "not cached (" + why_not + ")";
  if (!file.empty()) {
    try {
      t.save(file);
      where = "cached in " + file;
    } catch (const std::exception& e) {
      // a file the user named must be written; the default cache is only an optimisation
      if (named) throw cli::write_error("cannot save the table: " + file_message(e));
      where = "not cached (" + file_message(e) + ")";
    }
  }
  std::fprintf(stderr, "%s: table built in %.1f s, %s\n", program, secs, where.c_str());
  return std::make_shared<const force::capillary_table>(std::move(t));
}

template <int N>
law_factory tabulated_factory(const options& o, const table_choice& c) {
  auto table = get_table(o, c);
  return [table, o](double gamma, double theta) {
    return bind(force::tabulated<double, N>(gamma, theta, table, o.overlap));
  };
}

// ---- the law ------------------------------------------------------------------

bool known_law(std::string_view name) {
  if (name == "young-laplace" || name == "toroidal" || name == "tabulated") return true;
  for (auto n : force::closed_form_names)
    if (n == name) return true;
  return false;
}

law_factory make_factory(const options& o) {
  if (o.law == "young-laplace") {
    return [o](double g, double t) { return bind(force::young_laplace_law<double>(g, t, o.tolerance, o.overlap)); };
  }
  if (o.law == "toroidal")
    return [o](double g, double t) {
      return bind(force::toroidal<double>(g, t, o.rupture.value_or(bridge::rupture_rule::lian), o.overlap));
    };
  if (o.law == "tabulated") {
    if (o.table_size == "small") return tabulated_factory<table_choices[0].size.n_gap>(o, table_choices[0]);
    if (o.table_size == "medium") return tabulated_factory<table_choices[1].size.n_gap>(o, table_choices[1]);
    return tabulated_factory<table_choices[2].size.n_gap>(o, table_choices[2]);
  }
  return [o](double g, double t) {
    auto law = force::make_closed_form<double>(o.law, g, t, o.rupture, o.overlap);
    return bound_law([law](double R1, double R2, double V, double s) {
      return force::evaluate_once(law, R1, R2, V, s);
    });
  };
}

std::string list_laws() {
  std::string out = "law             default-rupture  source ([Key]: docs/references.md)\n";
  char buf[512];
  auto line = [&](std::string_view name, const char* rule, std::string_view source) {
    std::snprintf(buf, sizeof buf, "%-15s %-16s %.*s\n", std::string(name).c_str(), rule, int(source.size()),
                  source.data());
    out += buf;
  };
  line("young-laplace", "exact", force::young_laplace_law<>::source);
  line("toroidal", "lian", force::toroidal<>::source);
  line("tabulated", "exact", force::tabulated<>::source);
  for (auto name : force::closed_form_names) {
    const auto law = force::make_closed_form<double>(name, 0.072, 0.0);
    std::visit([&](const auto& l) { line(name, bridge::to_string(force::default_rupture(name)), l.source); }, law);
  }
  return out;
}

// ---- rows ---------------------------------------------------------------------

// The unit of a library parameter name ("" for a ratio such as V/R1^3).
std::string_view unit_of(std::string_view name) {
  if (name.find_first_of("/*^") != std::string_view::npos) return "";
  if (name.rfind("theta", 0) == 0) return "rad";
  if (name == "V") return "m^3";
  if (name == "gamma") return "N/m";
  if (name == "s" || name.rfind("R", 0) == 0) return "m";
  return "";
}

// The input columns a library parameter name refers to: "V/R_D^3" -> V, R1, R2.
std::vector<std::size_t> columns_of(std::string_view name) {
  std::vector<std::size_t> out;
  auto add = [&](std::size_t c) {
    for (auto k : out)
      if (k == c) return;
    out.push_back(c);
  };
  std::size_t i = 0;
  while (i < name.size()) {
    std::size_t j = i;
    while (j < name.size() && (std::isalnum(static_cast<unsigned char>(name[j])) || name[j] == '_')) ++j;
    const std::string_view tok = name.substr(i, j - i);
    if (tok == "R1") add(R1);
    else if (tok == "R2") add(R2);
    else if (tok == "R" || tok.rfind("R_", 0) == 0) add(R1), add(R2);  // R_D, R_g, R_min ...
    else if (tok.rfind("theta", 0) == 0) add(theta);
    else if (tok == "V") add(V);
    else if (tok == "gamma") add(gamma);
    else if (tok == "s") add(s);
    i = j > i ? j : j + 1;
  }
  return out;
}

struct layout {
  std::array<std::size_t, n_cols> index{};  // input column of each quantity
  bool theta_deg = false;                   // theta given as theta_deg
  text::header head;
  std::string name(std::size_t c) const { return head.name(index[c]); }
};

// "column 4 (V)" or "columns 1, 2, 4 (R1, R2, V)" for a library parameter name.
std::string where(const layout& l, std::string_view param) {
  auto cols = columns_of(param);
  if (cols.empty()) return std::string(param);
  std::sort(cols.begin(), cols.end(), [&](auto a, auto b) { return l.index[a] < l.index[b]; });
  std::string nums, names;
  for (auto c : cols) {
    nums += (nums.empty() ? "" : ", ") + std::to_string(l.index[c] + 1);
    names += (names.empty() ? "" : ", ") + l.name(c);
  }
  return (cols.size() > 1 ? "columns " : "column ") + nums + " (" + names + ")";
}

layout read_header(std::string_view line, const std::string& source, long line_no) {
  layout l;
  // other columns are passed through, whatever their names
  l.head = text::header(text::split(line, ','), source, line_no, {false, true});
  auto fail = [&](const std::string& why) { throw parse_error(source, line_no, why); };
  for (std::size_t c = 0; c < n_cols; ++c) {
    std::string_view n = col_names[c];
    if (c == theta) {
      const auto rad = l.head.count("theta"), deg = l.head.count("theta_deg");
      if (rad + deg == 0) fail("header: no column theta (radians) or theta_deg (degrees)");
      if (rad && deg) fail("header: both theta and theta_deg: give the angle once");
      l.theta_deg = deg > 0;
      if (l.theta_deg) n = "theta_deg";
    }
    const auto k = l.head.find(n);
    if (!k) fail("header: column " + std::string(n) + " is missing (required: R1,R2,theta or theta_deg,V,gamma,s)");
    if (l.head.count(n) > 1) fail("header: column " + std::string(n) + " appears twice");
    l.index[c] = *k;
  }
  if (l.head.count("f_N"))
    fail("header: already has a column f_N (this tool's output column): remove it before evaluating again");
  return l;
}

std::string output_note(const options& o, const layout& l) {
  std::string s = "# " + std::string(program) + " --law " + o.law + ": ";
  for (std::size_t k = 0; k < l.head.size(); ++k) {
    std::string u = "passed through";
    for (std::size_t c = 0; c < n_cols; ++c)
      if (l.index[c] == k) u = c == theta && l.theta_deg ? "deg" : std::string(col_units[c]);
    s += l.head.name(k) + " [" + u + "], ";
  }
  return s + sign_note + "\n";
}

int evaluate(const options& o, const std::string& file) {
  law_factory factory = make_factory(o);  // the table first: its errors come before any row
  cli::input in_file(file);
  text::line_reader in(in_file.stream(), in_file.source());
  auto skip = [](std::string_view line) { return line.empty() || line.front() == '#'; };

  std::optional<layout> lay;
  while (in.next()) {
    const std::string_view line = text::trim(in.line());
    if (skip(line)) continue;
    lay = read_header(line, in.source(), in.line_number());
    cli::put(output_note(o, *lay));
    cli::put(std::string(line) + ",f_N\n");
    break;
  }
  if (!lay) {
    in_file.check_read();
    throw cli::failure(cli::bad_input, in.source() + ": empty input: expected a header line R1,R2,theta,V,gamma,s "
                                                     "(theta_deg for degrees) and at least one row");
  }

  bound_law law;
  double law_gamma = NAN, law_theta = NAN;
  long rows = 0;
  char buf[40];
  while (in.next()) {
    const std::string_view line = text::trim(in.line());
    if (skip(line)) continue;
    const text::row row = text::split_row(line, in.source(), in.line_number(), ',', &lay->head);
    row.expect_size(lay->head.size());
    std::array<double, n_cols> v{};
    for (std::size_t c = 0; c < n_cols; ++c) v[c] = row.number(lay->index[c]);
    if (lay->theta_deg) v[theta] /= cli::deg_per_rad;
    double f = 0;
    try {
      if (!law || v[gamma] != law_gamma || v[theta] != law_theta) {
        law = nullptr;
        law = factory(v[gamma], v[theta]);
        law_gamma = v[gamma];
        law_theta = v[theta];
      }
      f = law(v[R1], v[R2], v[V], v[s]);
    } catch (const invalid_parameter& e) {  // a law's refusal: the columns it concerns, with units
      const std::string_view unit = unit_of(e.name());
      in.fail(where(*lay, e.name()) + ": " + cli::explain(e, unit, unit == "rad" && lay->theta_deg));
    } catch (const std::exception& e) {  // anything else a law throws: still one line naming the row
      in.fail(cli::options::strip(e.what()));
    }
    if (!std::isfinite(f))
      in.fail(std::string("the law gives a force that is not finite (") + (std::isnan(f) ? "nan" : f > 0 ? "inf" : "-inf") + ") for this row: the inputs are beyond "
              "what it can evaluate in double precision");
    std::snprintf(buf, sizeof buf, "%.17g", f == 0.0 ? 0.0 : f);  // no "-0" beyond rupture
    cli::put(std::string(line) + ',' + buf + '\n');
    ++rows;
  }
  in_file.check_read();
  if (rows == 0) throw cli::failure(cli::bad_input, in.source() + ": no rows after the header (nothing to evaluate)");
  return cli::ok;
}

int main_body(int argc, char** argv) {
  options o;
  bool list = false, help = false;
  cli::options opt(program);
  opt.text("--law", "NAME", "the force law (--list names them)", o.law);
  opt.flag("--list", list, "print every law with its source, then exit");
  opt.value("--rupture", "lian|willett", "rupture rule (default: the law's own)", [&](std::string_view v) {
    if (v == "lian") o.rupture = bridge::rupture_rule::lian;
    else if (v == "willett") o.rupture = bridge::rupture_rule::willett;
    else throw cli::usage_error("--rupture takes lian or willett, not '" + std::string(v) + "'");
  });
  opt.value("--overlap", "contact|zero", "force when s < 0: the contact value (default) or none",
            [&](std::string_view v) {
              if (v == "contact") o.overlap = force::overlap_policy::contact_value;
              else if (v == "zero") o.overlap = force::overlap_policy::zero;
              else throw cli::usage_error("--overlap takes contact or zero, not '" + std::string(v) + "'");
            });
  opt.value("--tolerance", "X", "young-laplace: relative tolerance, [1e-13, 1e-2] (default 1e-8)",
            [&](std::string_view v) {
              o.tolerance = text::option_double("--tolerance", v);
              o.tolerance_given = true;
            });
  opt.value("--table-size", "small|medium|large",
            "tabulated: " + size_text(table_choices[0].size) + ", " + size_text(table_choices[1].size) + " or " +
                size_text(table_choices[2].size) + " nodes (default large, the library's table_size{})",
            [&](std::string_view v) {
              o.table_given = true;
              for (const auto& c : table_choices)
                if (c.name == v) return void(o.table_size = std::string(v));
              throw cli::usage_error("--table-size takes small, medium or large, not '" + std::string(v) + "'");
            });
  opt.value("--table", "FILE", "tabulated: the table file (read, or built and saved if missing)",
            [&](std::string_view v) {
              o.table_file = std::string(v);
              o.table_given = true;
            });
  opt.flag("--help", help, "this text");
  opt.flag("-h", help, "the same");
  const auto files = opt.parse(argc, argv);
  if (help) {
    cli::put("usage: pendular-force --law NAME [options] FILE   (FILE, or - for standard input)\n"
             "       pendular-force --list\n"
             "Evaluates a capillary force law on each CSV row: header R1,R2,theta,V,gamma,s in any order\n"
             "(SI; theta in radians, or a column theta_deg in degrees); appends f_N, the force on sphere 2\n"
             "along n in newtons, > 0 repulsion, < 0 attraction. Tables are cached in\n"
             "${XDG_CACHE_HOME:-$HOME/.cache}/pendular/. Exit: 0 ok, 2 bad input, 64 usage, 74 write error.\n" +
             opt.help());
    return cli::ok;
  }
  if (list) {
    cli::put(list_laws());
    return cli::ok;
  }
  if (o.law.empty()) throw cli::usage_error("--law NAME is required (see --list)");
  if (!known_law(o.law)) throw cli::usage_error("unknown law '" + o.law + "' (see " + std::string(program) + " --list)");
  // an option the law does not use is a mistake, not something to ignore
  if (o.tolerance_given && o.law != "young-laplace") throw cli::usage_error("--tolerance applies to --law young-laplace");
  if (o.table_given && o.law != "tabulated") throw cli::usage_error("--table and --table-size apply to --law tabulated");
  if (o.rupture && (o.law == "young-laplace" || o.law == "tabulated"))
    throw cli::usage_error("--rupture: --law " + o.law + " finds the rupture distance itself");
  try {
    validate::in_range("--tolerance", o.tolerance, 1e-13, 1e-2, true);
  } catch (const invalid_parameter& e) {
    throw cli::usage_error(cli::explain(e, ""));
  }
  if (files.empty()) throw cli::usage_error("no input file (name one, or - for standard input)");
  if (files.size() > 1) throw cli::usage_error("one input file, not " + std::to_string(files.size()));
  return evaluate(o, files[0]);
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return main_body(argc, argv); });
}
