# Projects and load cases in the workstation: autosave and recovery, solving on a worker thread,
# results in the window.
target_sources(spinelab_app PRIVATE
    autosave.cpp
    autosave.h
    main_window_cases.cpp
    main_window_results.cpp
    solve_runner.cpp
    solve_runner.h
)
