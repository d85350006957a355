<?xml version="1.0" ?>
<!-- A ParaView GUI test: the Properties panel's "?" (help on its source) pressed once. -->
<pqevents>
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Help" command="activate" arg="" />
</pqevents>
