// tsim ops: operation counts of F_i and B_i per Table 1 row, measured with the counting scalar for
// each link of a robot and for a general link, beside the paper's Table 1; with --algorithm
// newton_euler, those of NF_i and NB_i beside the published closed form for the whole arm.
#include <array>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "tsim/runner/ops_cycles.hpp"
#include "tsim/formats/cpu_parameters.hpp"
#include "tsim/dynamics/algorithm_graphs.hpp"
#include "tsim/dynamics/newton_euler/operation_counts.hpp"
#include "tsim/dynamics/operation_counts.hpp"
#include "tsim/formats/config_files.hpp"
#include "tsim/formats/robot_json.hpp"

namespace tsim::tools {

namespace {

using dynamics::OpCounts;
using runner::OpsCycles;
using runner::cycles_json;
using runner::cycles_text;
using dynamics::Quantity;
using dynamics::TaskCounts;

// The paper's Table 1 (Romanowski & Wroblewski 1994, as restated in dynamics/README.md): per general link,
// sin, cos, mul, add for each quantity; the paper has no division.
struct PaperRow {
    Quantity quantity;
    std::uint64_t sin, cos, mul, add;
};
TaskCounts paper_counts(std::initializer_list<PaperRow> rows) {
    TaskCounts t;
    for (const PaperRow& r : rows) {
        t[r.quantity].sin = r.sin;
        t[r.quantity].cos = r.cos;
        t[r.quantity].mul = r.mul;
        t[r.quantity].add = r.add;
    }
    return t;
}
TaskCounts paper_forward() {
    return paper_counts({{Quantity::local_rotation, 1, 1, 4, 0},
                         {Quantity::local_position, 0, 0, 2, 0},
                         {Quantity::rotation_derivative, 0, 0, 27, 18},
                         {Quantity::rotation, 0, 0, 27, 18},
                         {Quantity::rotation_rate, 0, 0, 36, 27},
                         {Quantity::rotation_acceleration, 0, 0, 110, 81},
                         {Quantity::position, 0, 0, 9, 9},
                         {Quantity::position_derivative, 0, 0, 9, 6},
                         {Quantity::position_acceleration, 0, 0, 38, 30}});
}
TaskCounts paper_backward() {
    return paper_counts({{Quantity::mass_sum, 0, 0, 0, 1},
                         {Quantity::e, 0, 0, 12, 12},
                         {Quantity::D, 0, 0, 72, 63},
                         {Quantity::c, 0, 0, 12, 12},
                         {Quantity::tau, 0, 0, 51, 41}});
}

// The JSON output, built with nlohmann::json (the robot's name is escaped).
using Json = nlohmann::ordered_json;

Json counts_json(const OpCounts& c) { return {{"sin", c.sin}, {"cos", c.cos}, {"mul", c.mul}, {"add", c.add}, {"div", c.div}}; }

template <std::size_t N>
Json task_json(const TaskCounts& t, const std::array<Quantity, N>& rows) {
    Json r = Json::object();
    for (Quantity q : rows) r[std::string(dynamics::name_of(q))] = counts_json(t[q]);
    return {{"rows", std::move(r)}, {"total", counts_json(t.total())}};
}

Json link_json(const TaskCounts& f, const TaskCounts& b) {
    return {{"F", task_json(f, dynamics::forward_quantities)}, {"B", task_json(b, dynamics::backward_quantities)}};
}

Json prediction_json(const dynamics::LinkCounts& l) {
    return {{"F_input", counts_json(l.predict_forward_input)},
            {"B_input", counts_json(l.predict_backward_input)},
            {"B_own_input", counts_json(l.predict_own_forward_input)}};
}

// One link's (or the general link's) F and B counts and its prediction extras.
Json link_counts_json(const dynamics::LinkCounts& l) {
    Json out = link_json(l.forward, l.backward);
    out["prediction"] = prediction_json(l);
    return out;
}

std::string cell(const OpCounts& c) { return fmt::format("{}/{}", c.mul, c.add); }

template <std::size_t N>
void table_block(std::string& out, const char* title, const std::array<Quantity, N>& rows, const TaskCounts& paper,
                 const TaskCounts& general, const std::vector<const TaskCounts*>& links) {
    out += fmt::format("{:<10} {:>9} {:>9}", title, "paper", "general");
    for (std::size_t i = 0; i < links.size(); ++i) out += fmt::format(" {:>8}", fmt::format("link {}", i + 1));
    out += '\n';
    auto line = [&](const std::string& label, auto&& get) {
        out += fmt::format("{:<10} {:>9} {:>9}", label, get(paper), get(general));
        for (const TaskCounts* l : links) out += fmt::format(" {:>8}", get(*l));
        out += '\n';
    };
    for (Quantity q : rows) line(std::string(dynamics::name_of(q)), [q](const TaskCounts& t) { return cell(t[q]); });
    line("total", [](const TaskCounts& t) { return cell(t.total()); });
    line("sin,cos", [](const TaskCounts& t) { return fmt::format("{},{}", t.total().sin, t.total().cos); });
}

// --cycles: the generated code's cycles, with this CPU table and precision.
struct CyclesOptions {
    bool enabled = false;
    std::string cpu = "configs/hardware/t805.json";
    std::string code_model = "configs/hardware/code_model.json";
    std::string precision = "double";
};

// --cycles, for either algorithm: the cycles of the generated code of its two tasks (`forward`,
// `backward`: their names and rows), as JSON (`json`) or as text; nothing without --cycles.
struct CyclesReport {
    std::string text;
    Json json;
};
std::optional<CyclesReport> cycles_report(const CyclesOptions& cycles, bool json, const dynamics::LinkGraphs& general,
                                          const std::vector<dynamics::LinkGraphs>& links, runner::TaskRows forward,
                                          runner::TaskRows backward) {
    if (!cycles.enabled) return std::nullopt;
    const t805::CpuParameters cpu = formats::load_cpu_parameters(formats::locate("", cycles.cpu));
    const formats::CodeModel code = formats::load_code_model(formats::locate("", cycles.code_model));
    const t805::Precision precision =
        cycles.precision == "single" ? t805::Precision::single_precision : t805::Precision::double_precision;
    const runner::OpsCycles c{.cpu = cpu, .code = code, .precision = precision, .general = general, .links = links,
                              .forward = forward, .backward = backward};
    CyclesReport r;
    if (json) {
        r.json = cycles_json(c);
    } else {
        r.text = cycles_text(c);
    }
    return r;
}

int run_ops(const std::string& robot_path, const std::string& format, dynamics::Predictor predictor,
            const CyclesOptions& cycles) {
    const dynamics::Robot robot = formats::load_robot(formats::locate("", robot_path));
    std::vector<dynamics::LinkGraphs> link_graphs;
    dynamics::LinkGraphs general_graphs;
    const std::vector<dynamics::LinkCounts> links = dynamics::count_link_operations(robot, predictor, &link_graphs);
    const dynamics::LinkCounts general = dynamics::count_general_link(predictor, &general_graphs);
    const std::optional<CyclesReport> cycles_out =
        cycles_report(cycles, format == "json", general_graphs, link_graphs, {"F_i", "F", dynamics::forward_quantities},
                      {"B_i", "B", dynamics::backward_quantities});
    const TaskCounts pf = paper_forward(), pb = paper_backward();
    std::string out;
    if (format == "json") {
        Json items = Json::array();
        for (std::size_t i = 0; i < links.size(); ++i) {
            Json item = {{"index", i + 1}};
            item.update(link_counts_json(links[i]));
            items.push_back(std::move(item));
        }
        const Json report = {{"robot", robot.name},
                             {"predictor", dynamics::name_of(predictor)},
                             {"paper", link_json(pf, pb)},
                             {"general", link_counts_json(general)},
                             {"links", std::move(items)}};
        Json full = report;
        if (cycles_out) full["cycles"] = cycles_out->json;
        out = full.dump() + "\n";
    } else {
        out = fmt::format(
            "{}: operations per task instance, mul/add (add includes sub), measured with the counting scalar.\n"
            "paper = Table 1 (general link); general = this code on a link with every parameter non-zero.\n\n",
            robot.name.empty() ? robot_path : robot.name);
        std::vector<const TaskCounts*> f, b;
        for (const auto& l : links) {
            f.push_back(&l.forward);
            b.push_back(&l.backward);
        }
        table_block(out, "F_i", dynamics::forward_quantities, pf, general.forward, f);
        out += '\n';
        table_block(out, "B_i", dynamics::backward_quantities, pb, general.backward, b);
        out += fmt::format("\nprediction versions, {} predictor, extra mul/add to extrapolate inputs:\n", dynamics::name_of(predictor));
        out += fmt::format("{:<10} {:>9} {:>9}", "input", "paper", "general");
        for (std::size_t i = 0; i < links.size(); ++i) out += fmt::format(" {:>8}", fmt::format("link {}", i + 1));
        out += '\n';
        auto pline = [&](const char* label, OpCounts dynamics::LinkCounts::*m) {
            out += fmt::format("{:<10} {:>9} {:>9}", label, "-", cell(general.*m));
            for (const auto& l : links) out += fmt::format(" {:>8}", cell(l.*m));
            out += '\n';
        };
        pline("F<-F", &dynamics::LinkCounts::predict_forward_input);
        pline("B<-B", &dynamics::LinkCounts::predict_backward_input);
        pline("B<-F (2N)", &dynamics::LinkCounts::predict_own_forward_input);
        if (cycles_out) out += cycles_out->text;
    }
    std::fputs(out.c_str(), stdout);
    return exit_ok;
}

// Newton-Euler: NF_i's rows (its motion, then its inertial force and moment) and NB_i's.
std::vector<Quantity> newton_euler_forward_rows() {
    namespace ne = dynamics::newton_euler;
    std::vector<Quantity> rows(ne::forward_quantities.begin(), ne::forward_quantities.end());
    rows.insert(rows.end(), ne::inertial_quantities.begin(), ne::inertial_quantities.end());
    return rows;
}

Json rows_json(const TaskCounts& t, const std::vector<Quantity>& rows) {
    Json r = Json::object();
    for (Quantity q : rows) r[std::string(dynamics::name_of(q))] = counts_json(t[q]);
    return {{"rows", std::move(r)}, {"total", counts_json(t.total())}};
}

void newton_euler_block(std::string& out, const char* title, const std::vector<Quantity>& rows, const TaskCounts& general,
                        const std::vector<const TaskCounts*>& links) {
    out += fmt::format("{:<24} {:>9}", title, "general");
    for (std::size_t i = 0; i < links.size(); ++i) out += fmt::format(" {:>8}", fmt::format("link {}", i + 1));
    out += '\n';
    auto line = [&](const std::string& label, auto&& get) {
        out += fmt::format("{:<24} {:>9}", label, get(general));
        for (const TaskCounts* l : links) out += fmt::format(" {:>8}", get(*l));
        out += '\n';
    };
    for (Quantity q : rows) line(std::string(dynamics::name_of(q)), [q](const TaskCounts& t) { return cell(t[q]); });
    line("total", [](const TaskCounts& t) { return cell(t.total()); });
    line("sin,cos", [](const TaskCounts& t) { return fmt::format("{},{}", t.total().sin, t.total().cos); });
}

// The whole arm's operations beside Hollerbach 1980's closed form for the recursive Newton-Euler
// of Luh, Walker & Paul (about 150N - 48 multiplications and 131N - 48 additions for N general links).
int run_ops_newton_euler(const std::string& robot_path, const std::string& format, dynamics::Predictor predictor,
                         const CyclesOptions& cycles) {
    namespace ne = dynamics::newton_euler;
    const dynamics::Robot robot = formats::load_robot(formats::locate("", robot_path));
    const std::vector<ne::LinkCounts> links = ne::count_link_operations(robot);
    const ne::LinkCounts general = ne::count_general_link(dynamics::JointType::revolute);
    const std::uint64_t n = links.size();
    OpCounts arm;
    for (const auto& l : links) arm += l.forward.total() + l.backward.total();
    const OpCounts one = general.forward.total() + general.backward.total();
    const std::uint64_t closed_mul = 150 * n - 48, closed_add = 131 * n - 48;
    const std::vector<Quantity> forward_rows = newton_euler_forward_rows();
    const std::vector<Quantity> backward_rows(ne::backward_quantities.begin(), ne::backward_quantities.end());
    // --cycles: NF_i's and NB_i's generated code, from the graphs `tsim run` times.
    std::optional<CyclesReport> cycles_out;
    if (cycles.enabled) {
        const auto algorithm = dynamics::Algorithm::newton_euler;
        cycles_out = cycles_report(cycles, format == "json", dynamics::general_link_graphs(algorithm, predictor),
                                   dynamics::link_graphs(algorithm, robot, predictor), {"NF_i", "NF", forward_rows},
                                   {"NB_i", "NB", backward_rows});
    }
    std::string out;
    if (format == "json") {
        Json items = Json::array();
        for (std::size_t i = 0; i < links.size(); ++i)
            items.push_back({{"index", i + 1}, {"NF", rows_json(links[i].forward, forward_rows)}, {"NB", rows_json(links[i].backward, backward_rows)}});
        const Json report = {{"robot", robot.name},
                             {"algorithm", "newton_euler"},
                             {"general", {{"NF", rows_json(general.forward, forward_rows)}, {"NB", rows_json(general.backward, backward_rows)}}},
                             {"links", std::move(items)},
                             {"arm", {{"robot", counts_json(arm)},
                                      {"general_links", {{"mul", n * one.mul}, {"add", n * one.add}}},
                                      {"hollerbach_1980", {{"mul", closed_mul}, {"add", closed_add}}}}}};
        Json full = report;
        if (cycles_out) full["cycles"] = std::move(cycles_out->json);
        out = full.dump() + "\n";
    } else {
        out = fmt::format(
            "{}: Newton-Euler operations per task instance, mul/add (add includes sub), measured with the counting scalar.\n"
            "general = this code on a link with every parameter non-zero.\n\n",
            robot.name.empty() ? robot_path : robot.name);
        std::vector<const TaskCounts*> f, b;
        for (const auto& l : links) {
            f.push_back(&l.forward);
            b.push_back(&l.backward);
        }
        newton_euler_block(out, "NF_i", forward_rows, general.forward, f);
        out += '\n';
        newton_euler_block(out, "NB_i", backward_rows, general.backward, b);
        out += fmt::format("\nwhole arm, N = {} joints, mul/add: this robot {}, {} general links {}/{}, "
                           "Hollerbach 1980 (150N-48 / 131N-48) {}/{}\n",
                           n, cell(arm), n, n * one.mul, n * one.add, closed_mul, closed_add);
        if (cycles_out) out += cycles_out->text;
    }
    std::fputs(out.c_str(), stdout);
    return exit_ok;
}

}  // namespace

void register_ops(CLI::App& app, CommandRunner& runner) {
    struct Options {
        std::string robot, format = "table", predictor = "linear", algorithm = "lagrange";
        CyclesOptions cycles;
    };
    auto o = std::make_shared<Options>();
    auto* cmd = app.add_subcommand(
        "ops",
        "Operation counts of F_i and B_i per Table 1 row, measured by running the tasks with a counting\n"
        "scalar: for each link of the robot (first/last link, zero DH terms and prismatic joints need\n"
        "fewer) and for a general link, beside the paper's Table 1.\n"
        "Example: tsim ops --robot configs/robots/puma560.json --format json");
    cmd->add_option("--robot", o->robot, "robot file (JSON)")->required();
    cmd->add_option("--format", o->format, "output format")->check(CLI::IsMember({"table", "json"}))->capture_default_str();
    cmd->add_option("--predictor", o->predictor, "predictor whose extra operations are listed")
        ->check(CLI::IsMember({"hold", "linear"}))
        ->capture_default_str();
    cmd->add_option("--algorithm", o->algorithm, "whose tasks: the paper's Lagrangian F_i, B_i or Newton-Euler's NF_i, NB_i")
        ->check(CLI::IsMember({"lagrange", "newton_euler"}))
        ->capture_default_str();
    cmd->add_flag("--cycles", o->cycles.enabled,
                  "also the processor cycles of the generated T805 code, per Table 1 row and instruction class, and the integer cycles hidden under the FPU's arithmetic");
    cmd->add_option("--cpu", o->cycles.cpu, "CPU parameter file for --cycles")->capture_default_str();
    cmd->add_option("--code-model", o->cycles.code_model, "code generator's parameter file for --cycles")->capture_default_str();
    cmd->add_option("--precision", o->cycles.precision, "floating-point precision for --cycles")
        ->check(CLI::IsMember({"single", "double"}))
        ->capture_default_str();
    cmd->callback([o, &runner] {
        runner = [o] {
            const dynamics::Predictor predictor = o->predictor == "hold" ? dynamics::Predictor::hold : dynamics::Predictor::linear;
            if (o->algorithm == "newton_euler") return run_ops_newton_euler(o->robot, o->format, predictor, o->cycles);
            return run_ops(o->robot, o->format, predictor, o->cycles);
        };
    });
}

}  // namespace tsim::tools
