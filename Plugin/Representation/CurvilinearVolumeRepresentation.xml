<!-- SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  Server-manager configuration of the "Curvilinear Volume" representation: the
  representation proxy (vtkCurvilinearVolumeRepresentation, with the client-side proxy
  class vtkSMCurvilinearVolumeRepresentationProxy) and its registration as a
  representation type of StructuredGridRepresentation, which ParaView 5.11 uses for
  vtkStructuredGrid and for composite datasets whose leaves are all structured grids.
  Properties that ParaView's own representations already have (colour map, opacity
  function, unit distance, lighting coefficients, transform) are shared with them, so the
  colour map editor, the opacity editor and the Lighting section drive this type too.
-->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <CurvilinearVolumeRepresentationProxy name="CurvilinearVolumeRepresentation"
      class="vtkCurvilinearVolumeRepresentation"
      processes="client|renderserver|dataserver">
      <Documentation
        short_help="Direct CPU ray casting of structured grids.">
        Volume renders a vtkStructuredGrid, or a multi-block dataset of structured grids,
        by casting rays through the curvilinear cells directly: no tetrahedralization, no
        resampling. Interleaving blocks are composited in depth order, in serial and in
        parallel runs; the volume intermixes with opaque geometry.
      </Documentation>
      <InputProperty command="SetInputConnection" name="Input">
        <DataTypeDomain composite_data_supported="1" name="input_type">
          <DataType value="vtkStructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain attribute_type="any-except-field" name="input_array_any" />
        <Documentation>Set the input to the representation.</Documentation>
      </InputProperty>
      <IntVectorProperty command="SetVisibility" default_values="1" name="Visibility"
        number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Set the visibility for this representation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetForceUseCache" default_values="0" is_internal="1"
        name="ForceUseCache" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Cache the representation irrespective of the view (comparative
        views).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetForcedCacheKey" default_values="none"
        is_internal="1" name="ForcedCacheKey" number_of_elements="1">
        <DoubleRangeDomain name="range" />
        <Documentation>Cache key used when ForceUseCache is on.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty command="SetInputArrayToProcess" element_types="0 0 0 0 2"
        name="ColorArrayName" no_custom_default="1" number_of_elements="5">
        <RepresentedArrayListDomain input_domain_name="input_array_any" name="array_list">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </RepresentedArrayListDomain>
        <Documentation>The point or cell array to render. Point arrays are interpolated
        trilinearly in each cell, cell arrays are constant in each cell. For an array
        with several components, the component or the magnitude is the one chosen in the
        colour map.</Documentation>
      </StringVectorProperty>
      <ProxyProperty command="SetColor" name="LookupTable">
        <ProxyGroupDomain name="groups">
          <Group name="transfer_functions" />
        </ProxyGroupDomain>
        <Documentation>Colour transfer function (ParaView's colour map).</Documentation>
      </ProxyProperty>
      <ProxyProperty command="SetScalarOpacity" name="ScalarOpacityFunction">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>Opacity transfer function (the colour map editor's opacity
        curve).</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty command="SetScalarOpacityUnitDistance" default_values="1"
        name="ScalarOpacityUnitDistance" number_of_elements="1">
        <BoundsDomain mode="approximate_cell_length" name="bounds">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>Length, in world units, over which the opacity of the transfer
        function is reached: a larger value makes the volume more transparent. The same
        property as for ParaView's "Volume".</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetShade" default_values="0" name="Shade"
        number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Phong shading with the gradient of the field as normal, lit by the
        view's lights (Ambient, Diffuse, Specular and SpecularPower in the Lighting
        section). Off: emission and absorption only.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetAmbient" default_values="0.0" name="Ambient"
        number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>Ambient lighting coefficient of the shaded volume.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDiffuse" default_values="1.0" name="Diffuse"
        number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>Diffuse lighting coefficient of the shaded volume.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecular" default_values="0.0" name="Specular"
        number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>Specular lighting coefficient of the shaded volume.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecularPower" default_values="100.0"
        name="SpecularPower" number_of_elements="1">
        <DoubleRangeDomain max="100" min="0" name="range" />
        <Documentation>Specular exponent of the shaded volume.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetBlendMode" default_values="0" name="BlendMode"
        number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Composite" value="0" />
          <Entry text="Maximum Intensity" value="1" />
          <Entry text="Minimum Intensity" value="2" />
        </EnumerationDomain>
        <Documentation>Composite: emission and absorption along each ray. Maximum or
        Minimum Intensity: the extreme value along each ray, through the transfer
        functions.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetTolerance" default_values="0.25"
        name="Tolerance" number_of_elements="1">
        <DoubleRangeDomain max="255" min="0.001" name="range" />
        <Documentation>The error each pixel may have, in 1/255 of its premultiplied RGBA
        values. The Cell Walk integrates each piece of a ray inside a cell to its share of
        it, taking more samples where the field or the transfer function changes fast and
        fewer where they do not; rays stop once what they would leave out is within it.
        Smaller is slower and more accurate.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSampleDistance" default_values="0"
        name="SampleDistance" number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>With the Cell Walk, the longest step between samples inside a cell,
        in world units (0: no bound beyond what the tolerance asks for). With the report's
        locators, the distance between samples (0: half each grid's median cell size;
        their error falls with the square of the distance).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetLocatorStrategy" default_values="0"
        name="LocatorStrategy" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Cell Walk" value="0" />
          <Entry text="Nearest Point, Heuristic" value="1" />
          <Entry text="Nearest Point, Fixed Step" value="2" />
          <Entry text="Exhaustive" value="3" />
        </EnumerationDomain>
        <Documentation>How the rays are sampled. Cell Walk (the default) follows each ray
        from cell to cell through the faces it crosses and integrates every piece inside a
        cell to the tolerance. The nearest grid point searches are the report's strategies:
        fixed steps, each sample's cell found from the grid point nearest to it; Exhaustive
        searches the whole grid for every sample and is for measurements only.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetEarlyTerminationThreshold" default_values="-1"
        name="EarlyTerminationThreshold" number_of_elements="1">
        <DoubleRangeDomain max="1" min="-1" name="range" />
        <Documentation>Opacity at which a ray stops. -1 (the default) derives it from the
        tolerance, so what a ray leaves out stays within it; at 0.995 at most 0.5% of the
        light behind is lost; 1 never stops early.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetInteractiveUpdateRate" default_values="30"
        name="InteractiveUpdateRate" number_of_elements="1">
        <DoubleRangeDomain max="100" min="1" name="range" />
        <Documentation>Frames per second the volume aims for while the camera is dragged:
        its image resolution is lowered as much as needed (down to one ray per 10 x 10
        pixels) to take at most 1 / rate seconds. The view's own drawing comes on top,
        so the default of 30 keeps the whole frame above 10 per second. Full resolution
        again when the mouse is released.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetPosition" default_values="0 0 0" name="Position"
        number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>Translation of the volume.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetScale" default_values="1 1 1" name="Scale"
        number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>Scale of the volume.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetOrientation" default_values="0 0 0"
        name="Orientation" number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>Rotation of the volume (degrees about x, y, z).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetOrigin" default_values="0 0 0" name="Origin"
        number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>Centre of rotation and scaling.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetPickable" default_values="1" name="Pickable"
        number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Whether the volume can be picked.</Documentation>
      </IntVectorProperty>
    </CurvilinearVolumeRepresentationProxy>

    <Extension name="StructuredGridRepresentation">
      <Documentation>
        Adds the representation type "Curvilinear Volume" to structured grids and to
        multi-block datasets of structured grids.
      </Documentation>
      <RepresentationType subproxy="CurvilinearVolumeRepresentation"
        text="Curvilinear Volume" />
      <SubProxy>
        <Proxy name="CurvilinearVolumeRepresentation" proxygroup="representations"
          proxyname="CurvilinearVolumeRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <Property name="Shade" />
          <Property name="BlendMode" />
          <Property name="Tolerance" />
          <Property name="SampleDistance" panel_visibility="advanced" />
          <Property name="EarlyTerminationThreshold" panel_visibility="advanced" />
          <Property name="LocatorStrategy" panel_visibility="advanced" />
          <Property name="InteractiveUpdateRate" panel_visibility="advanced" />
        </ExposedProperties>
      </SubProxy>
      <!-- ScalarOpacityUnitDistance is the one "Volume" exposes; shared from it, it drives
           this type too, so it is listed here rather than exposed a second time. -->
      <PropertyGroup label="Curvilinear Volume">
        <Property name="ScalarOpacityUnitDistance" />
        <Property name="Shade" />
        <Property name="BlendMode" />
        <Property name="Tolerance" />
        <Property name="SampleDistance" />
        <Property name="EarlyTerminationThreshold" />
        <Property name="LocatorStrategy" />
        <Property name="InteractiveUpdateRate" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Representation" value="Curvilinear Volume" />
        </Hints>
      </PropertyGroup>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
