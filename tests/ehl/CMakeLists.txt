# Tests of the ehl library and the ehl_tables tool.
