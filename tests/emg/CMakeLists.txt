# tests of the EMG pipeline and recordings
