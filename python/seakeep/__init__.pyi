from os import PathLike
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

Source = Union[str, PathLike[str], Mapping[str, Any]]

__version__: str

class SeakeepError(RuntimeError): ...

class InputError(ValueError):
    problems: List[Dict[str, Any]]
    kind: Optional[str]
    def __init__(self, problems: List[Dict[str, Any]], kind: Optional[str] = ...) -> None: ...

def run(
    source: Source,
    side_inputs: Optional[Mapping[str, Union[str, PathLike[str]]]] = ...,
    workbook: Union[str, PathLike[str], None] = ...,
    progress: Union[None, bool, str, Callable[[Dict[str, Any]], Any]] = ...,
) -> Dict[str, Any]: ...
def check(
    source: Source,
    side_inputs: Optional[Mapping[str, Union[str, PathLike[str]]]] = ...,
    progress: Union[None, bool, str, Callable[[Dict[str, Any]], Any]] = ...,
) -> List[str]: ...
def template(kind: str) -> Dict[str, Any]: ...
def models() -> List[Dict[str, Any]]: ...
def schemas() -> Tuple[Dict[str, Any], Dict[str, Any]]: ...
def to_pandas(doc: Union[Mapping[str, Any], Sequence[Mapping[str, Any]]], table: Optional[str] = None) -> Any: ...
