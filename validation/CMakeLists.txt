# Validation cases are added here by later commits.
