#Numerical analysis of sweeps : summary statistics, space - filling designs and sensitivity
#estimators.Plain numbers in and out(no JSON, no experiment framework) : the sweep layer
#(sim) turns them into documents.
add_library(gremlins_analysis statistics.cpp design.cpp sensitivity.cpp morris.cpp)
    gremlins_layer(gremlins_analysis analysis)
        target_link_libraries(gremlins_analysis PUBLIC gremlins_des)
