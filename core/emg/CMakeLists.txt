# EMG pipeline and recordings
