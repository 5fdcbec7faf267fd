format: mllm-search.scenario/1
id: office-none-05
title: An engineer grabs a quiet room to debug a payment outage
environment: office
schedule_type: none
start_time: "08:15"
time_limit_min: 45
robot_start: {region: cubicles_west}
query: >-
  The payment service is down. Find Felix Wagner, a software engineer in a black t-shirt with a
  laptop and headphones, and give him the hardware security key he asked for.
target:
  name: Felix Wagner
  appearance: {role: engineer, clothing: black t-shirt, accessories: [laptop, headphones]}
  itinerary:
    - {region: meeting_rooms_north, from: "08:02", to: "11:00", activity: debugging the payment outage, near: computer}
database:
  - "Incident #311 opened 07:45: payment service outage; incident lead Felix Wagner."
  - "Team chat 07:58 Felix Wagner: 'grabbing a quiet room by the back entrance to debug the outage, ping me there'."
  - "North Meeting Rooms booked 08:00-11:00 by Felix Wagner: incident room."
  - "Desk allocation: Felix Wagner, Open Cubicles."
  - "Staff Kitchen: the dishwasher will be emptied at 09:00."
distractors:
  - name: Amir Haddad
    appearance: {role: engineer, clothing: black t-shirt, accessories: [laptop]}
    itinerary:
      - {region: open_cubicles, from: "07:50", to: "12:00", activity: supporting the incident, near: computer}
  - name: Kofi Mensah
    appearance: {role: engineer, clothing: orange t-shirt, accessories: [headphones]}
    itinerary:
      - {region: meeting_rooms_north, from: "08:05", to: "10:30", activity: helping to debug, near: chair}
  - name: Tom Reyes
    appearance: {role: engineer, clothing: grey sweater}
    itinerary:
      - {region: cubicles_west, from: "08:00", to: "12:00", activity: desk work, near: desk}
rationale: >-
  No schedule, but he is leading the outage, said he took a quiet room by the back entrance, and
  booked the North Meeting Rooms 08:00-11:00 as the incident room, so they are the most likely
  place; his Open Cubicles desk is the fallback. Amir Haddad there wears the same black t-shirt
  with a laptop but no headphones.
