from enum import Enum


class GetJobResultsFormatType0(str, Enum):
    JSON = "json"
    NDJSON = "ndjson"

    def __str__(self) -> str:
        return str(self.value)
