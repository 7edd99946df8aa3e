<?xml version="1.0" encoding="UTF-8"?>
<!-- What only Parachute's FMI 3.0 modelDescription has (the generator adds it to the one it
     writes from Parachute.xml): the names of the event indicators, in order. FMI 3.0 lists
     them as variables (ModelStructure/EventIndicator); FMI 2.0 only counts them
     (numberOfEventIndicators) and has no place to name them (an Annotations element inside a
     ScalarVariable is valid FMI 2.0, but the `fmi` crate's importer refuses it), so
     Parachute.xml declares them as local continuous Reals and this file names them. -->
<Fmi3Extensions>
  <EventIndicator name="z_shock"/>
  <EventIndicator name="z_steady"/>
</Fmi3Extensions>
