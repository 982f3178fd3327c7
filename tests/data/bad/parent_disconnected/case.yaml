what: an evolution parent whose seat floats above its legs
workflow:
  parent: shape
error: parent floating is not connected
