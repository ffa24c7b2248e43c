#include "bearing_sim/app/bearing_sim_app.hpp"
#include "common/core/error.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    try {
        return bearing::run_bearing_sim(argc, argv);
    } catch (const common::Error& e) {
        std::cerr << "bearing_sim: error: " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "bearing_sim: internal error: " << e.what() << "\n";
    }
    return 1;
}
