// an empty pm p-file: the first required variable is named
