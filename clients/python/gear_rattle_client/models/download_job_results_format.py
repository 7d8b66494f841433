from enum import Enum


class DownloadJobResultsFormat(str, Enum):
    ARROW = "arrow"
    CSV = "csv"
    PARQUET = "parquet"

    def __str__(self) -> str:
        return str(self.value)
