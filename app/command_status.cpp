#include "app/command_status.hpp"

#include <filesystem>
#include <iostream>
#include <new>

#include "engine/core/input_error.hpp"

namespace cellsim::app {

int checkedOnly(const std::string& command) {
    std::cout << "cellsim " << command << ": every input is valid; nothing run or written (--check)\n";
    return kExitOk;
}

int runCommand(const std::string& command, const std::function<int()>& body) {
    const std::string who = "cellsim" + (command.empty() ? std::string() : " " + command);
    try {
        return body();
    } catch (const InputError& e) {
        std::cerr << who << ": error: " << e.what() << "\n";
        return kExitInput;
    } catch (const OutputError& e) {
        std::cerr << who << ": error: " << e.what() << "\n";
        return kExitInput;
    } catch (const std::filesystem::filesystem_error& e) {
        // A path the user gave that the file system refuses (missing, a directory, no permission, disk full).
        std::cerr << who << ": error: " << e.what() << "\n";
        return kExitInput;
    } catch (const std::ios_base::failure& e) {
        std::cerr << who << ": error: reading or writing a file failed: " << e.what() << "\n";
        return kExitInput;
    } catch (const RunUnstable& e) {
        std::cerr << who << ": stopped: " << e.what() << "\n";
        return kExitUnstable;
    } catch (const std::bad_alloc&) {
        std::cerr << who << ": failed: out of memory (a smaller scene, fewer particles or frames may fit)\n";
        return kExitUnstable;
    } catch (const std::exception& e) {
        std::cerr << who << ": failed: " << e.what() << "\n";
        return kExitUnstable;
    } catch (...) {
        std::cerr << who << ": failed: unknown error\n";
        return kExitUnstable;
    }
}

}  // namespace cellsim::app
