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
        </EnumerationDomain>
        <Documentation>How the volume rendering integral is evaluated along
        each ray segment through a cell. Average: one colour and attenuation
        per segment, the mean of its two ends (fast, blurs strong gradients).
        Partial Pre-Integration: colour and attenuation vary linearly along the
        segment; the integral comes from a precomputed Psi table (accurate for
        any optical depth).</Documentation>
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
         distance too (as PPIScalarOpacityUnitDistance). -->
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
            <Property name="ScalarOpacityUnitDistance" exposed_name="PPIScalarOpacityUnitDistance" />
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
            <Property name="ScalarOpacityUnitDistance" exposed_name="PPIScalarOpacityUnitDistance" />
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
