#include "x_session.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace cellsim::test {
namespace {

using Clock = std::chrono::steady_clock;

void sleepFor(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

bool exited(pid_t pid, int* status = nullptr) {
    int st = 0;
    const pid_t r = waitpid(pid, &st, WNOHANG);
    if (r == pid && status) *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r == pid;
}

void stop(pid_t& pid) {
    if (pid <= 0) return;
    int status = 0;
    if (!exited(pid, &status)) {
        kill(pid, SIGTERM);
        for (int i = 0; i < 50 && !exited(pid); ++i) sleepFor(0.05);
        if (kill(pid, 0) == 0) {
            kill(pid, SIGKILL);
            waitpid(pid, nullptr, 0);
        }
    }
    pid = -1;
}

}  // namespace

bool haveCommand(const std::string& name) {
    return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

double Probe::number(const std::string& key) const {
    const auto it = fields.find(key);
    return it == fields.end() ? NAN : std::strtod(it->second.c_str(), nullptr);
}

double Probe::param(const std::string& id) const {
    const auto it = params.find(id);
    return it == params.end() ? NAN : it->second;
}

std::string Probe::text(const std::string& key) const {
    const auto it = fields.find(key);
    return it == fields.end() ? "" : it->second;
}

XServer::XServer(int width, int height) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
        close(fds[0]);
        const std::string fd = std::to_string(fds[1]);
        const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
        freopen("/dev/null", "w", stderr);
        execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", screen.c_str(), "-nolisten", "tcp",
               "-noreset", static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    std::string number;
    char c = 0;
    while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;  // Xvfb writes the display number when ready
    close(fds[0]);
    if (!number.empty()) display_ = ":" + number;
}

XServer::~XServer() { stop(pid_); }

GuiApp::GuiApp(const XServer& x, const std::string& dir, const std::vector<std::string>& args)
    : display_(x.display()), dir_(dir), probe_path_(dir + "/probe.txt"), log_(dir + "/gui.log") {
    std::remove(probe_path_.c_str());
    pid_ = fork();
    if (pid_ == 0) {
        if (chdir(dir_.c_str()) != 0) _exit(126);
        setenv("DISPLAY", display_.c_str(), 1);
        freopen(log_.c_str(), "w", stdout);
        dup2(fileno(stdout), fileno(stderr));
        std::vector<std::string> all = {CELLSIM_BINARY, "gui"};
        all.insert(all.end(), args.begin(), args.end());
        all.push_back("--probe");
        all.push_back(probe_path_);
        std::vector<char*> argv;
        for (std::string& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
}

GuiApp::~GuiApp() { stop(pid_); }

std::string GuiApp::logText() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Probe GuiApp::probe() const {
    Probe p;
    std::ifstream in(probe_path_);
    std::string line;
    while (std::getline(in, line)) {
        if (line == "end") {
            p.valid = true;
            break;
        }
        std::istringstream s(line);
        std::string key;
        s >> key;
        if (key == "param" || key == "editing") {
            std::string id;
            double v = NAN;
            s >> id >> v;
            (key == "param" ? p.params : p.editing)[id] = v;
        } else if (key == "rect") {
            std::string id;
            Rect r;
            s >> id >> r.x0 >> r.y0 >> r.x1 >> r.y1;
            p.rects[id] = r;
        } else {
            std::string rest;
            std::getline(s, rest);
            if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
            p.fields[key] = rest;
        }
    }
    if (p.valid) {
        std::istringstream w(p.text("window"));
        w >> win_x_ >> win_y_;
    }
    return p;
}

bool GuiApp::waitFor(const std::function<bool(const Probe&)>& pred, double timeout_s, Probe* last) const {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
        const Probe p = probe();
        if (last && p.valid) *last = p;
        if (p.valid && pred(p)) return true;
        if (!running()) return false;
        sleepFor(0.05);
    }
    return false;
}

bool GuiApp::waitFrames(int frames, double timeout_s) const {
    const double start = probe().number("frame");
    return waitFor([&](const Probe& p) { return p.number("frame") >= start + frames; }, timeout_s);
}

bool GuiApp::running() const {
    if (pid_ <= 0) return false;
    if (exited(pid_, &exit_status_)) pid_ = -1;
    return pid_ > 0;
}

int GuiApp::wait(double timeout_s) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
        if (!running()) return exit_status_;
        sleepFor(0.05);
    }
    stop(pid_);
    return -1;
}

void GuiApp::xdo(const std::string& args) const {
    const std::string cmd = "DISPLAY=" + display_ + " xdotool " + args + " > /dev/null 2>&1";
    [[maybe_unused]] const int r = std::system(cmd.c_str());
}

void GuiApp::moveTo(double x, double y) const {
    xdo("mousemove " + std::to_string(win_x_ + static_cast<int>(std::lround(x))) + " " +
        std::to_string(win_y_ + static_cast<int>(std::lround(y))));
}

void GuiApp::press(const std::string& key) const {
    xdo("key " + key);
    waitFrames(3);
}

void GuiApp::click(const Rect& r) const {
    moveTo(0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1));
    waitFrames(2);
    xdo("mousedown 1");
    waitFrames(2);
    xdo("mouseup 1");
    waitFrames(3);
}

Probe GuiApp::drag(double x0, double x1, double y, int steps) const {
    moveTo(x0, y);
    waitFrames(2);
    xdo("mousedown 1");
    waitFrames(2);
    for (int i = 1; i <= steps; ++i) {
        moveTo(x0 + (x1 - x0) * i / steps, y);
        waitFrames(1);
    }
    waitFrames(3);
    const Probe during = probe();
    xdo("mouseup 1");
    waitFrames(3);
    return during;
}

}  // namespace cellsim::test
