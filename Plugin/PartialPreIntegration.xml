<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- ParaView's unstructured-grid volume representation with
         vtkPartialPreIntegrationMapper as its only mapper. Everything else
         (input handling, tetrahedralization, ordered compositing, LOD,
         colour map, opacity function, unit distance) is inherited. -->
    <RepresentationProxy name="PartialPreIntegrationRepresentation"
                         class="vtkPartialPreIntegrationRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation short_help="Volume rendering with partial pre-integration.">
        Volume-renders the cells of an unstructured (or structured) grid, or a
        composite of them, by cell projection with partial pre-integration
        (Moreland and Angel 2004): colour and attenuation vary linearly along
        each ray segment through a cell. Non-tetrahedral cells are
        tetrahedralized first, as by the stock Volume representation.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" override="1">
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkUnstructuredGridBase" />
          <DataType value="vtkStructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array_any" />
        <Documentation>Set the input to the representation.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectMapper"
                            command="SetActiveVolumeMapper"
                            default_values="Partial Pre-Integration"
                            number_of_elements="1"
                            override="1"
                            panel_visibility="never">
        <StringListDomain name="list">
          <String value="Partial Pre-Integration" />
        </StringListDomain>
        <Documentation>This representation always renders with
        vtkPartialPreIntegrationMapper; the stock mappers belong to the
        Volume representation.</Documentation>
      </StringVectorProperty>

      <!-- The mapper's settings: one block each, forwarded by
           vtkPartialPreIntegrationRepresentation::Set<Name>, and one
           <Property> line in the "Partial Pre-Integration" group below. -->
      <IntVectorProperty name="IntegrationMode"
                         label="Integration Mode"
                         command="SetIntegrationMode"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Average" />
          <Entry value="1" text="Partial Pre-Integration" />
          <Entry value="2" text="Exact" />
        </EnumerationDomain>
        <Documentation>How the volume rendering integral is evaluated along
        each ray segment through a cell. Average: one colour and attenuation
        per segment, the mean of its two ends (fast, blurs strong gradients).
        Partial Pre-Integration: colour and attenuation vary linearly along the
        segment; the integral comes from a precomputed Psi table (accurate for
        any optical depth). Exact: the same integral with Psi in closed form
        per fragment (no table; slower, the accuracy ceiling).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PsiTableSize"
                         label="Psi Table Size"
                         command="SetPsiTableSize"
                         number_of_elements="1"
                         default_values="512"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="4096" />
        <Documentation>Size N of the N x N Psi table used by Partial
        Pre-Integration (float texture, 4 N^2 bytes). The default 512 keeps the
        table's error in Psi below 7e-5; larger tables are more accurate and
        use more GPU memory. Ignored in Average mode.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitAtTransferFunctionNodes"
                         label="Split At Transfer Function Nodes"
                         command="SetSplitAtTransferFunctionNodes"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Each ray segment is integrated between the colour and
        opacity nodes it crosses (those where the function bends): exact for
        piecewise-linear transfer functions, so narrow opacity peaks inside
        cells are not lost. On: cells that nodes cut are drawn once per
        interval while such pieces are few (at most 2.5 per cell), else once,
        the fragment shader looping over the nodes. Off: always the loop.
        Both are exact; the choice is speed.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AttenuationConvention"
                         label="Attenuation Convention"
                         command="SetAttenuationConvention"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear (unstructured grids)" />
          <Entry value="1" text="Logarithmic (image data)" />
        </EnumerationDomain>
        <Documentation>How opacity becomes attenuation per unit length.
        Linear: opacity / unit distance, as ParaView's other unstructured-grid
        volume mappers. Logarithmic: -ln(1 - opacity) / unit distance, what
        image-data volume rendering implies, so one transfer function looks the
        same on image data and on this grid; opacity 1 is opaque.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DepthSortMode"
                         label="Visibility Order"
                         command="SetDepthSortMode"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cell Centre" />
          <Entry value="1" text="Power Distance" />
          <Entry value="2" text="Topological" />
        </EnumerationDomain>
        <Documentation>How cells are ordered back to front each frame.
        Topological (default): face neighbours in order (exact for convex
        meshes), power distance elsewhere. Power Distance: circumsphere power
        distance (exact for Delaunay meshes). Cell Centre: the distance of each
        cell's centre, as ParaView's Projected Tetra.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PerPixelOverlaps"
                         label="Per-Pixel Overlaps"
                         command="SetPerPixelOverlaps"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Where cells overlap (a deformed mesh with inverted
        cells), composite the pixels they cover per pixel, in the order of the
        segments' midpoints along each ray (exact; memory for the fragments
        there). Topological order only; off: the order alone.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ImageSampleDistance"
                            label="Image Sample Distance"
                            command="SetImageSampleDistance"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="16" />
        <Documentation>Render the volume at 1/d of the view's resolution and
        magnify it (bilinear). 1 renders every pixel. Each ray's integral stays
        exact; the image gets coarser and the fragment work falls as 1/d^2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InteractiveImageSampleDistance"
                            label="Interactive Image Sample Distance"
                            command="SetInteractiveImageSampleDistance"
                            number_of_elements="1"
                            default_values="2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="16" />
        <Documentation>The same for interactive renders (the render window's
        desired update rate at least 1 frame per second, as VTK's interactors
        set it while the mouse moves). 1 turns the trade off; still renders are
        not affected.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="VolumeLOD"
                         label="Volume LOD"
                         command="SetVolumeLOD"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>While the mouse moves over a mesh larger than the view's
        LOD Threshold, draw a coarse volume (the mesh resampled on a grid of
        about Volume LOD Cells tetrahedra) instead of ParaView's outline. Still
        renders are not affected.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VolumeLODCells"
                         label="Volume LOD Cells"
                         command="SetVolumeLODCells"
                         number_of_elements="1"
                         default_values="15000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1000" max="10000000" />
        <Documentation>About how many tetrahedra the coarse volume of
        interactive renders has (Volume LOD): fewer draw faster and blurrier.</Documentation>
      </IntVectorProperty>
      <!-- Isosurfaces of the coloured array inside the volume. The stock
           unstructured-grid volume representation has no isosurface, shade
           or blend mode properties to share, so these are ours, with the
           names, commands and domains of the image volume representation's
           (UniformGridVolumeRepresentation): Python's IsosurfaceValues,
           Shade and BlendMode work as they do for image data. -->
      <IntVectorProperty name="IsosurfacesInVolume"
                         label="Isosurfaces In Volume"
                         command="SetIsosurfacesInVolume"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Draw the isosurfaces of the coloured array (the
        Isosurfaces values) inside the volume, exactly and in depth order:
        each ray integrates the volume up to a surface, composites the surface
        (its colour from the colour map, opacity Isosurface Opacity) and
        integrates the rest. No polygons are made.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetBlendMode"
                         default_values="0"
                         name="BlendMode"
                         number_of_elements="1">
        <EnumerationDomain name="enum">
          <!-- See vtkVolumeMapper::BlendModes -->
          <Entry text="Composite" value="0" />
          <Entry text="Isosurface" value="5" />
        </EnumerationDomain>
        <Documentation>Composite: the volume (with the isosurfaces when
        Isosurfaces In Volume is on). Isosurface: the isosurfaces alone, as
        the image volume representation draws them.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty animateable="1"
                            command="SetIsosurfaceValue"
                            label="Isosurfaces"
                            name="IsosurfaceValues"
                            number_of_elements="0"
                            number_of_elements_per_command="1"
                            repeat_command="1"
                            set_number_command="SetNumberOfIsosurfaces"
                            use_index="1">
        <ArrayRangeDomain name="scalar_range">
          <RequiredProperties>
            <Property function="Input" name="Input" />
            <Property function="ArraySelection" name="ColorArrayName" />
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>The values of the isosurfaces (of the coloured array).
        Values outside the array's range draw nothing.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="IsosurfacesInVolume" value="1" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="BlendMode" value="5" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IsosurfaceOpacity"
                            label="Isosurface Opacity"
                            command="SetIsosurfaceOpacity"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="-1" max="1" />
        <Documentation>Opacity of every isosurface; a negative value takes
        the opacity function's value at each isosurface's value.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="IsosurfacesInVolume" value="1" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="BlendMode" value="5" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetShade"
                         default_values="0"
                         name="Shade"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Light the isosurfaces (Phong, the view's lights, the
        cell's scalar gradient as the normal: flat per tetrahedron). The
        volume itself is not lit.</Documentation>
      </IntVectorProperty>
      <!-- end of PartialPreIntegrationRepresentation -->
    </RepresentationProxy>

    <!-- "Partial Pre-Integration" in the Representation list of unstructured
         grids and of structured grids (and of composites of them): the two
         Extension blocks are the same but for their name. The sub-proxy
         shares the stock volume representation's properties (colour map,
         opacity function, Scalar Opacity Unit Distance, ...; ParaView's sharing
         is one way, stock to ours) so that switching between "Volume" and
         "Partial Pre-Integration" keeps them. The stock "Volume Rendering"
         group is shown for "Volume" only, so our group shows the unit
         distance too (as PPIScalarOpacityUnitDistance); an edit there goes
         back to the stock property (vtkPartialPreIntegrationAutoColoring's
         observer), so it is one value. -->
    <Extension name="UnstructuredGridRepresentation">
      <RepresentationType subproxy="PartialPreIntegrationRepresentation"
                          text="Partial Pre-Integration" />
      <SubProxy>
        <Proxy name="PartialPreIntegrationRepresentation"
               proxygroup="representations"
               proxyname="PartialPreIntegrationRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Partial Pre-Integration">
            <Property name="IntegrationMode" />
            <Property name="PsiTableSize" />
            <Property name="SplitAtTransferFunctionNodes" />
            <Property name="AttenuationConvention" />
            <Property name="DepthSortMode" />
            <Property name="PerPixelOverlaps" />
            <Property name="ImageSampleDistance" />
            <Property name="InteractiveImageSampleDistance" />
            <Property name="VolumeLOD" />
            <Property name="VolumeLODCells" />
            <Property name="ScalarOpacityUnitDistance" exposed_name="PPIScalarOpacityUnitDistance" />
            <Property name="IsosurfacesInVolume" />
            <Property name="BlendMode" />
            <Property name="IsosurfaceValues" />
            <Property name="IsosurfaceOpacity" />
            <Property name="Shade" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Partial Pre-Integration" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="StructuredGridRepresentation">
      <RepresentationType subproxy="PartialPreIntegrationRepresentation"
                          text="Partial Pre-Integration" />
      <SubProxy>
        <Proxy name="PartialPreIntegrationRepresentation"
               proxygroup="representations"
               proxyname="PartialPreIntegrationRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Partial Pre-Integration">
            <Property name="IntegrationMode" />
            <Property name="PsiTableSize" />
            <Property name="SplitAtTransferFunctionNodes" />
            <Property name="AttenuationConvention" />
            <Property name="DepthSortMode" />
            <Property name="PerPixelOverlaps" />
            <Property name="ImageSampleDistance" />
            <Property name="InteractiveImageSampleDistance" />
            <Property name="VolumeLOD" />
            <Property name="VolumeLODCells" />
            <Property name="ScalarOpacityUnitDistance" exposed_name="PPIScalarOpacityUnitDistance" />
            <Property name="IsosurfacesInVolume" />
            <Property name="BlendMode" />
            <Property name="IsosurfaceValues" />
            <Property name="IsosurfaceOpacity" />
            <Property name="Shade" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Partial Pre-Integration" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
