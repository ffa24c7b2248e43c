# ehl: steady and transient EHL point-contact solvers (MPI-free) and the MPI sweep layer;
# ehl_tables: the command-line tool on top.
