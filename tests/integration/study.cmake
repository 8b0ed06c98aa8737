# shoal-study (tools/study): command line, resumable batch runs, the paper report.
if(TARGET shoal-study)
  shoal_shell_test(study_cli study/cli.sh LABELS study TIMEOUT 60)
  shoal_shell_test(study_run_resume study/run_resume.sh LABELS study TIMEOUT 600)
  shoal_shell_test(study_paper_small study/paper_small.sh LABELS study TIMEOUT 1200)
  shoal_shell_test(study_generalize_small study/generalize_small.sh LABELS study TIMEOUT 600)
  shoal_shell_test(study_calibrate_small study/calibrate_small.sh LABELS study TIMEOUT 300)
endif()
