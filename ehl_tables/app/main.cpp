#include "common/core/error.hpp"
#include "ehl_tables/app/heap_policy.hpp"
#include "ehl_tables/app/solve_app.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    ehl::keep_freed_heap_memory();
    try {
        return ehl::run_ehl_tables(argc, argv);
    } catch (const common::Error& e) {
        std::cerr << "ehl_tables: error: " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "ehl_tables: internal error: " << e.what() << "\n";
    }
    return 1;
}
